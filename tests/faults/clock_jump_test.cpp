// Clock jumps must not freeze SLAM. One MBOT_ODOMETRY or LIDAR stamped 10 s, 1 h or INT64_MAX
// ahead is an outlier: it is rejected and counted, and the run goes on exactly as without it. A
// real change of time base (every stamp moves by an hour) is followed after a few messages, with
// the buffers reset. Messages are fed in arrival order through SlamRunner, as the live process does.
#include <gtest/gtest.h>

#include <mbot_lcm_msgs/lidar_t.hpp>
#include <mbot_lcm_msgs/pose2D_t.hpp>

#include <cstdint>
#include <limits>
#include <vector>

#include "common/conversions.hpp"
#include "common/stamp_gate.hpp"
#include "slam/slam_runner.hpp"
#include "synthetic_world.hpp"

namespace botlab::slam {
namespace {

constexpr int64_t kSecond = 1'000'000;
constexpr int64_t kMax = std::numeric_limits<int64_t>::max();

SlamParams small_params() { return testing::world_slam_params(0.05, 60); }

struct Fault {
  enum Kind { kNone, kOdometry, kLidar, kShiftAll } kind = kNone;
  int64_t stamp_offset = 0;  // from the message it is injected after; for kShiftAll, the shift
};

struct RunResult {
  std::vector<StampedPose> trajectory;
  SlamCounters counters;
  size_t poses_after_fault = 0;
};

// A 6 s synthetic drive; the fault goes in after the 15th scan.
RunResult run(const Fault& fault) {
  static const OccupancyGrid world = testing::make_world(0.05);
  testing::SyntheticOptions o;
  o.duration = 6.0;
  o.still_time = 0.5;
  o.rays = 180;
  static const testing::SyntheticLog log = testing::make_log(world, o);
  SlamRunner runner(small_params(), Mode::kFullSlam);
  size_t oi = 0;
  int64_t shift = 0;
  size_t before_fault = 0;
  for (size_t k = 0; k < log.scans.size(); ++k) {
    const LaserScan& scan = log.scans[k];
    while (oi < log.odometry.size() && log.odometry[oi].utime <= scan.end_time() + 20'000) {
      runner.on_odometry(to_lcm(log.odometry[oi].pose, log.odometry[oi].utime + shift), log.odometry[oi].utime);
      ++oi;
    }
    runner.on_lidar(testing::to_lidar(scan, shift), scan.end_time());
    if (k == 15) {
      const int64_t base = scan.end_time();
      const auto far = [&](int64_t offset) { return offset > kMax - base ? kMax : base + offset; };
      if (fault.kind == Fault::kOdometry) runner.on_odometry(to_lcm(log.odometry[oi].pose, far(fault.stamp_offset)), base);
      if (fault.kind == Fault::kLidar) {
        const LaserScan& next = log.scans[k + 1];
        mbot_lcm_msgs::lidar_t m = testing::to_lidar(next, 0);
        const int64_t end = far(fault.stamp_offset);
        m.utime = end - (next.end_time() - next.utime);
        for (size_t i = 0; i < m.times.size(); ++i) m.times[i] = end - (next.end_time() - next.times[i]);
        runner.on_lidar(m, base);
      }
      if (fault.kind == Fault::kShiftAll) shift = fault.stamp_offset;
      before_fault = runner.trajectory().size();
    }
  }
  RunResult r;
  r.trajectory = runner.trajectory();
  r.counters = runner.slam().counters();
  r.poses_after_fault = r.trajectory.size() - before_fault;
  return r;
}

}  // namespace

TEST(ClockJump, OneFutureStampIsRejectedAndChangesNothing) {
  const RunResult clean = run({});
  ASSERT_GT(clean.trajectory.size(), 30u);
  EXPECT_EQ(clean.counters.clock_rejected, 0);
  for (const Fault f : {Fault{Fault::kOdometry, 10 * kSecond}, Fault{Fault::kOdometry, 3600 * kSecond},
                        Fault{Fault::kOdometry, kMax}, Fault{Fault::kOdometry, -3600 * kSecond},
                        Fault{Fault::kLidar, 10 * kSecond}, Fault{Fault::kLidar, 3600 * kSecond},
                        Fault{Fault::kLidar, kMax}}) {
    SCOPED_TRACE(::testing::Message() << "kind " << f.kind << " offset " << f.stamp_offset);
    const RunResult r = run(f);
    EXPECT_EQ(r.counters.clock_rejected, 1);
    EXPECT_EQ(r.counters.clock_resets, 0);
    ASSERT_EQ(r.trajectory.size(), clean.trajectory.size()) << "SLAM_POSE stopped after the fault";
    EXPECT_EQ(r.trajectory.back().utime, clean.trajectory.back().utime);
    EXPECT_EQ(r.trajectory.back().pose.x, clean.trajectory.back().pose.x);
    EXPECT_EQ(r.trajectory.back().pose.y, clean.trajectory.back().pose.y);
  }
}

TEST(ClockJump, ANewTimeBaseIsFollowedAfterAFewMessages) {
  const RunResult clean = run({});
  for (const int64_t shift : {-3600 * kSecond, 3600 * kSecond}) {
    SCOPED_TRACE(shift);
    const RunResult r = run({Fault::kShiftAll, shift});
    EXPECT_EQ(r.counters.clock_resets, 1);
    EXPECT_LE(r.counters.clock_rejected, 4);  // the confirming odometry and at most one scan
    // At most the scans around the switch are lost.
    EXPECT_GE(r.poses_after_fault + 2, clean.poses_after_fault);
  }
}

TEST(StampGate, GapsInSparseDataAreNotClockJumps) {
  // A CARMEN-style log: a message every 3-30 s, stamped at its arrival (plus a steady offset).
  StampGate gate(5.0, 3);
  int64_t t = 1'000'000'000;
  for (int i = 0; i < 50; ++i) {
    t += (3 + (i * 7) % 28) * kSecond;
    EXPECT_EQ(gate.check(t + 250'000, t), StampGate::Verdict::kAccept) << i;
  }
  EXPECT_EQ(gate.rejected(), 0);
}

TEST(StampGate, AStampFarFromItsArrivalIsAnOutlierAndAgreeingOnesAreANewTimeBase) {
  StampGate gate(5.0, 3);
  const int64_t t = 5'000 * kSecond;
  EXPECT_EQ(gate.check(t, t), StampGate::Verdict::kAccept);
  EXPECT_EQ(gate.check(t + 10 * kSecond, t + 20'000), StampGate::Verdict::kReject);
  EXPECT_EQ(gate.check(kMax, t + 40'000), StampGate::Verdict::kReject);
  EXPECT_EQ(gate.check(std::numeric_limits<int64_t>::min(), t + 50'000), StampGate::Verdict::kReject);
  EXPECT_EQ(gate.check(t + 60'000, t + 60'000), StampGate::Verdict::kAccept);
  // Every stamp moves by an hour: followed at the third.
  EXPECT_EQ(gate.check(t + 3600 * kSecond, t + 80'000), StampGate::Verdict::kReject);
  EXPECT_EQ(gate.check(t + 3600 * kSecond + 20'000, t + 100'000), StampGate::Verdict::kReject);
  EXPECT_EQ(gate.check(t + 3600 * kSecond + 40'000, t + 120'000), StampGate::Verdict::kJump);
  EXPECT_EQ(gate.check(t + 3600 * kSecond + 60'000, t + 140'000), StampGate::Verdict::kAccept);
  EXPECT_EQ(gate.rejected(), 5);
  EXPECT_EQ(gate.jumps(), 1);
}

}  // namespace botlab::slam
