#pragma once
// A LIDAR safety layer in the spirit of nav2's collision monitor, without I/O: it takes the latest
// scan (as points in the robot frame, with the scan's age) and the commanded body velocity, and
// returns the command limited so that the robot can always stop before it touches anything seen.
//
// The zone checked is the band the footprint (a disc of footprint_radius, from the robot model,
// widened by side_margin) sweeps along the commanded motion: straight ahead (or behind when
// reversing), along the arc v/ω when turning. For each scan point in that band the free travel
// ("gap") is the distance the footprint's edge can move along the motion before it meets the
// point, less the distance already driven since the scan (|v|·age). The command's forward speed
// is capped at the largest speed that still stops within gap - stop_margin with max_deceleration
// after a reaction of reaction_time_s:
//   v_allowed(gap) = a·(-t + sqrt(t² + 2·(gap - stop_margin)/a))
// - stop zone: gap <= stop_margin: forward speed 0 (the turn rate is kept);
// - slow-down zone: gap <= stop_margin + stopping distance at the commanded speed + slowdown_distance:
//   the speed is capped by v_allowed (the slow-down zone grows with the commanded speed).
// A disc does not sweep anything new when it turns in place, so rotation in place is always
// allowed. The lidar does not see closer than its minimum range; stop_margin should keep the
// stop zone outside that blind ring (0.15 m from the lidar on the MBot: 4.75 cm beyond a
// 0.1025 m footprint), and what enters the ring anyway (approached at an angle, or passed close
// by) comes from BlindRingMemory: mbot_motion_controller checks the scan's points plus the
// remembered ones inside the ring. A stale scan (older than max_scan_age_s) or none at all: the command
// passes unchanged (stale_scan_stops = false, reported) or the forward speed is 0.
#include <cstdint>
#include <optional>
#include <vector>

#include <mbot_lcm_msgs/lidar_t.hpp>

#include "common/occupancy_grid.hpp"
#include "common/pose2d.hpp"
#include "motion/blind_ring_memory.hpp"
#include "motion/carrot_controller.hpp"

namespace botlab::motion {

struct SafetyParams {
  bool enabled = true;
  double max_deceleration = 1.5;   // m/s², what the robot can brake with
  double reaction_time_s = 0.1;    // s, command period + firmware response before braking starts
  double stop_margin = 0.06;       // m, gap left at a stop (beyond the footprint)
  double slowdown_distance = 0.0;  // m, extra slow-down zone beyond the stopping distance (reported only)
  double side_margin = 0.02;       // m, the swept band is the footprint widened by this on each side
  double max_scan_age_s = 0.5;     // s, older scans are stale
  bool stale_scan_stops = false;   // stale or missing scan: false = pass the command (reported), true = stop
  double max_arc_angle_deg = 180.0;  // how far along a turning arc points count (deg)
  BlindRingParams blind_ring;        // remembered points inside the lidar's blind ring (the process adds them)

  template <class V>
  void visit(V& v) {
    v("enabled", enabled, "limit MBOT_VEL_CMD by the LIDAR stop and slow-down zones");
    v("max_deceleration", max_deceleration, "m/s^2 the robot can brake with");
    v("reaction_time_s", reaction_time_s, "s before braking starts (command period, firmware response)");
    v("stop_margin", stop_margin, "m; the robot stops this far from an obstacle (keep beyond the lidar's blind ring)");
    v("slowdown_distance", slowdown_distance, "m; slow-down zone reported this far beyond the stopping distance");
    v("side_margin", side_margin, "m; the band swept by the footprint is widened by this on each side");
    v("max_scan_age_s", max_scan_age_s, "s; a scan older than this is stale");
    v("stale_scan_stops", stale_scan_stops, "a stale or missing scan stops forward motion (else passes, reported)");
    v("max_arc_angle_deg", max_arc_angle_deg, "deg; points farther along a turning arc are ignored");
    v.section("blind_ring", blind_ring);
  }
};

enum class SafetyZone : int8_t { kClear = 0, kSlowdown = 1, kStop = 2, kStale = 3 };
const char* to_string(SafetyZone zone);

struct SafetyResult {
  VelocityCommand command;           // the limited command
  SafetyZone zone = SafetyZone::kClear;
  double gap = -1.0;                 // m, free travel to the nearest point in the band (-1: none)
  bool limited = false;              // the forward speed was reduced
};

/// The scan's returns as points in the robot frame (the lidar at `mount`); zero, non-finite and
/// out-of-[min_range, max_range] ranges are dropped.
std::vector<Point2> scan_points(const mbot_lcm_msgs::lidar_t& scan, const Pose2D& mount, double min_range = 0.01,
                                double max_range = 12.0);

class SafetyLayer {
 public:
  SafetyLayer(const SafetyParams& params, double footprint_radius);

  /// Limits `cmd` given the scan points (robot frame, metres) and the scan's age (s). Pass
  /// nullptr for no scan at all.
  SafetyResult limit(const VelocityCommand& cmd, const std::vector<Point2>* points, double scan_age_s) const;

  /// Distance the robot needs to stop from speed v (reaction plus braking), m.
  double stopping_distance(double v) const;
  /// Largest speed that stops within `gap` (less the stop margin), m/s.
  double allowed_speed(double gap) const;
  /// Free travel of the footprint along the motion (v, ω) to the nearest point in its swept
  /// band; nullopt when no point is in the band.
  std::optional<double> free_travel(double v, double omega, const std::vector<Point2>& points) const;

  const SafetyParams& params() const { return params_; }
  double footprint_radius() const { return radius_; }

 private:
  SafetyParams params_;
  double radius_;
};

}  // namespace botlab::motion
