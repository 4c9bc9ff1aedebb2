#pragma once
// rplidar_driver's parameters (config section "rplidar").
#include <string>

namespace botlab::rplidar {

struct RplidarParams {
  int keep_every = 1;          // publish every N-th node of a revolution
  std::string order = "time";  // "time": rays in acquisition order; "theta": ascending theta
  double angle_offset = 0.0;   // rad, added to every (counter-clockwise) theta: the mounting yaw
  int min_nodes = 30;          // a shorter revolution is dropped (counted)
  int max_nodes = 8192;        // a longer one (no start flag seen) is dropped
  double response_timeout_s = 1.0;    // wait for info/health/scan descriptor
  double no_data_timeout_s = 2.0;     // scanning but no node for this long: restart the lidar
  double reconnect_interval_s = 1.0;  // between attempts to open the device
  double reset_wait_s = 2.0;          // after a RESET (health error) before talking again
  bool motor_control = true;          // drive the motor through DTR (clear = spin, set = stop)

  template <class V>
  void visit(V& v) {
    v("keep_every", keep_every, "publish every N-th node of a revolution (the A1's standard scan gives ~2000/s)");
    v("order", order, "ray order: 'time' (acquisition order, thetas descending) or 'theta' (ascending)");
    v("angle_offset", angle_offset, "rad added to every counter-clockwise theta (mounting yaw)");
    v("min_nodes", min_nodes, "drop revolutions with fewer nodes");
    v("max_nodes", max_nodes, "drop revolutions with more nodes (start flag lost)");
    v("response_timeout_s", response_timeout_s, "seconds to wait for a response descriptor");
    v("no_data_timeout_s", no_data_timeout_s, "seconds without a node before the lidar is restarted");
    v("reconnect_interval_s", reconnect_interval_s, "seconds between attempts to open the device");
    v("reset_wait_s", reset_wait_s, "seconds to wait after a RESET");
    v("motor_control", motor_control, "control the motor through DTR");
  }
};

/// Throws std::invalid_argument naming the bad field.
void validate(const RplidarParams& params);

}  // namespace botlab::rplidar
