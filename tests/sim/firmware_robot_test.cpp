// The simulated Pico stamps its telemetry with the time its sample was taken: the odometry
// heading at stamp t is the robot's heading at t, not at the start of the tick before it. A lag
// between odometry and the lidar/truth clocks is a heading error proportional to the turn rate
// that SLAM cannot tell from a map error.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/pose2d.hpp"
#include "firmware/control/calibration.hpp"
#include "sim/firmware_robot.hpp"

using namespace botlab;

namespace {

struct Sample {
  double t;      // seconds
  double theta;  // unwrapped
};

double interpolate_theta(const std::vector<Sample>& s, double t) {
  if (t <= s.front().t) return s.front().theta;
  if (t >= s.back().t) return s.back().theta;
  std::size_t lo = 0, hi = s.size() - 1;
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    (s[mid].t <= t ? lo : hi) = mid;
  }
  const double f = (t - s[lo].t) / (s[hi].t - s[lo].t);
  return s[lo].theta + f * (s[hi].theta - s[lo].theta);
}

/// Mean squared difference between the odometry's heading change over a window and the truth's
/// over the same window shifted by lag (odometry stamped lag seconds after the truth it shows).
double mismatch(const std::vector<Sample>& odo, const std::vector<Sample>& truth, double lag) {
  constexpr double kWindow = 0.1;
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0, j = 0; i < odo.size(); i += 4) {
    while (j < odo.size() && odo[j].t < odo[i].t + kWindow) ++j;
    if (j >= odo.size()) break;
    const double d_odo = odo[j].theta - odo[i].theta;
    const double d_true = interpolate_theta(truth, odo[j].t - lag) - interpolate_theta(truth, odo[i].t - lag);
    sum += (d_odo - d_true) * (d_odo - d_true);
    ++n;
  }
  return sum / n;
}

}  // namespace

TEST(FirmwareRobot, OdometryIsStampedAtTheTimeOfItsSample) {
  constexpr double kStepHz = 220.0, kDt = 1.0 / kStepHz;
  constexpr int64_t kStart = 1'700'000'000'000'000;
  sim::FirmwareRobot robot(plant::PlantParams{}, firmware::FirmwareParams{}, firmware::table2_calibration(),
                           Pose2D{}, 7);
  mbot_lcm_msgs::timestamp_t sync;
  sync.utime = kStart;
  robot.on_timesync(sync);

  std::vector<Sample> odo, truth;
  double odo_unwrapped = 0.0, true_unwrapped = 0.0, last_odo = 0.0, last_true = 0.0;
  for (int k = 1; k <= static_cast<int>(12.0 * kStepHz); ++k) {
    const double t = k * kDt;
    if (k % 220 == 0) {  // the bridge's 1 Hz timesync, exact here
      sync.utime = kStart + static_cast<int64_t>(std::llround((k - 1) * kDt * 1e6));
      robot.on_timesync(sync);
    }
    if (k % 9 == 0) {  // 24 Hz commands: a swept turn rate while creeping forward
      mbot_lcm_msgs::twist2D_t cmd{};
      cmd.vx = 0.1f;
      cmd.wz = static_cast<float>(2.0 * std::sin(2.0 * M_PI * t / 2.5));
      robot.on_velocity_command(cmd);
    }
    robot.step(kDt);
    const Pose2D p = robot.true_pose();
    true_unwrapped += angle_diff(p.theta, last_true);
    last_true = p.theta;
    truth.push_back({t, true_unwrapped});
    const auto& tel = robot.telemetry();
    ASSERT_TRUE(tel.valid);
    odo_unwrapped += angle_diff(tel.odometry.theta, last_odo);
    last_odo = tel.odometry.theta;
    odo.push_back({static_cast<double>(tel.odometry.utime - kStart) * 1e-6, odo_unwrapped});
  }
  // The robot really turned, fast.
  ASSERT_GT(std::abs(truth[truth.size() / 2].theta - truth[truth.size() / 2 - 140].theta), 1.0);

  double best_lag = 0.0, best = 1e9;
  for (double lag = -0.006; lag <= 0.006 + 1e-9; lag += 0.0005) {
    const double e = mismatch(odo, truth, lag);
    if (e < best) best = e, best_lag = lag;
  }
  EXPECT_LE(std::abs(best_lag), 0.001) << "odometry stamps are " << best_lag * 1e3 << " ms late";
  // The same robot stamping one tick (4.5 ms) late would fit that lag far better than none.
  EXPECT_LT(mismatch(odo, truth, 0.0), 0.5 * mismatch(odo, truth, kDt));
}
