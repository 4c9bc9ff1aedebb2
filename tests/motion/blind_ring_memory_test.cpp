#include <gtest/gtest.h>

#include "motion/blind_ring_memory.hpp"
#include "motion/safety_layer.hpp"

namespace botlab::motion {
namespace {

constexpr double kFootprint = 0.1025;

TEST(BlindRingMemory, APostTheRobotDrivesUpToStillStopsItInsideTheBlindRing) {
  // A post 0.3 m ahead is in the scan; 0.2 m later it is 0.1 m from the lidar, inside its 0.15 m
  // blind ring, and the scan no longer has it. The remembered point stops forward motion there.
  BlindRingMemory memory(BlindRingParams{}, {});
  const std::vector<Point2> seen{{0.3, 0.0}, {0.3, 0.02}, {2.0, 1.0}};
  memory.add_scan(seen, {1.0, 1.0, 0.0}, 1'000'000);
  EXPECT_EQ(memory.size(), 2u) << "only the close points are kept";
  const Pose2D later{1.2, 1.0, 0.0};
  EXPECT_TRUE(memory.blind_points({1.0, 1.0, 0.0}, 1'100'000).empty()) << "still visible: the scan has it";
  const std::vector<Point2> blind = memory.blind_points(later, 1'500'000);
  ASSERT_EQ(blind.size(), 2u);
  EXPECT_NEAR(blind[0].x, 0.1, 1e-9);
  EXPECT_NEAR(blind[0].y, 0.0, 1e-9);
  const SafetyLayer safety(SafetyParams{}, kFootprint);
  const std::vector<Point2> now_seen{{2.0, 1.0}};  // what the scan shows at `later`
  EXPECT_EQ(safety.limit({0.2, 0.0}, &now_seen, 0.0).command.v, 0.2) << "without the memory it drives on";
  std::vector<Point2> checked = now_seen;
  checked.insert(checked.end(), blind.begin(), blind.end());
  const SafetyResult r = safety.limit({0.2, 0.0}, &checked, 0.0);
  EXPECT_EQ(r.zone, SafetyZone::kStop);
  EXPECT_EQ(r.command.v, 0.0);
}

TEST(BlindRingMemory, TurnedAndOldPointsAndTheDisabledMemory) {
  BlindRingMemory memory(BlindRingParams{}, {});
  memory.add_scan({{0.3, 0.0}}, {0.0, 0.0, 0.0}, 0);
  // Turned 90 deg left after driving 0.2 m: the point is on the robot's right, 0.1 m away.
  const std::vector<Point2> b = memory.blind_points({0.2, 0.0, M_PI / 2}, 1'000'000);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_NEAR(b[0].x, 0.0, 1e-9);
  EXPECT_NEAR(b[0].y, -0.1, 1e-9);
  EXPECT_TRUE(memory.blind_points({0.2, 0.0, 0.0}, 3'100'000).empty()) << "older than keep_s";
  memory.add_scan({}, {0.2, 0.0, 0.0}, 3'200'000);
  EXPECT_EQ(memory.size(), 0u) << "expired points are dropped";
  BlindRingParams off;
  off.enabled = false;
  BlindRingMemory none(off, {});
  none.add_scan({{0.3, 0.0}}, {}, 0);
  EXPECT_TRUE(none.blind_points({0.2, 0.0, 0.0}, 1).empty());
}

}  // namespace
}  // namespace botlab::motion
