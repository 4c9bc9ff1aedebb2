#pragma once
// Dead reckoning (report eq. 4) with the measured tick interval, and gyrodometry (eqs. 5-6):
// per tick the heading change is the gyro's when it differs from the encoders' by more than a
// threshold, else the encoders'. The position update uses the mid-point heading of the tick.
namespace botlab::firmware {

struct OdometryPose {
  double x = 0.0, y = 0.0, theta = 0.0;  // theta wrapped to (-pi, pi]
};

class Odometry {
 public:
  Odometry() = default;
  Odometry(bool use_gyro, double threshold) : use_gyro_(use_gyro), threshold_(threshold) {}

  /// vx, wz from the encoders over this tick, gyro_dtheta the gyro's heading change over it
  /// (ignored when !gyro_valid), dt the measured interval (s).
  void update(double vx, double wz_encoders, double gyro_dtheta, bool gyro_valid, double dt);
  void reset(const OdometryPose& pose) { pose_ = pose; }
  const OdometryPose& pose() const { return pose_; }
  /// Ticks on which the gyro's heading change was taken.
  long gyro_ticks() const { return gyro_ticks_; }

 private:
  bool use_gyro_ = true;
  double threshold_ = 0.0002;
  OdometryPose pose_;
  long gyro_ticks_ = 0;
};

double wrap_pi(double angle);

}  // namespace botlab::firmware
