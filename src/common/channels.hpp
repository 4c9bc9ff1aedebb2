#pragma once
// LCM channel names of the MBot stack (docs/protocol.md §2). Use these, never string literals.

namespace botlab::channels {

// Serial bridge (Pico <-> host).
inline constexpr const char* kTimesync = "MBOT_TIMESYNC";            // timestamp_t, host -> Pico, 1 Hz
inline constexpr const char* kOdometry = "MBOT_ODOMETRY";            // pose2D_t
inline constexpr const char* kOdometryReset = "MBOT_ODOMETRY_RESET";  // pose2D_t
inline constexpr const char* kEncoders = "MBOT_ENCODERS";            // mbot_encoders_t
inline constexpr const char* kEncodersReset = "MBOT_ENCODERS_RESET";  // mbot_encoders_t
inline constexpr const char* kImu = "MBOT_IMU";                      // mbot_imu_t
inline constexpr const char* kVelCmd = "MBOT_VEL_CMD";               // twist2D_t
inline constexpr const char* kVel = "MBOT_VEL";                      // twist2D_t
inline constexpr const char* kMotorVelCmd = "MBOT_MOTOR_VEL_CMD";    // mbot_motor_vel_t
inline constexpr const char* kMotorVel = "MBOT_MOTOR_VEL";           // mbot_motor_vel_t
inline constexpr const char* kMotorPwmCmd = "MBOT_MOTOR_PWM_CMD";    // mbot_motor_pwm_t
inline constexpr const char* kMotorPwm = "MBOT_MOTOR_PWM";           // mbot_motor_pwm_t
inline constexpr const char* kAnalogIn = "MBOT_ANALOG_IN";           // mbot_analog_t

// Autonomy.
inline constexpr const char* kLidar = "LIDAR";                       // lidar_t
inline constexpr const char* kSlamPose = "SLAM_POSE";                // pose2D_t
inline constexpr const char* kSlamMap = "SLAM_MAP";                  // occupancy_grid_t, ~1 Hz
inline constexpr const char* kSlamParticles = "SLAM_PARTICLES";      // particles_t
inline constexpr const char* kSlamStatus = "SLAM_STATUS";            // slam_status_t, ~1 Hz
inline constexpr const char* kSystemReset = "MBOT_SYSTEM_RESET";     // mbot_slam_reset_t
inline constexpr const char* kControllerPath = "CONTROLLER_PATH";    // path2D_t, path[0] = current pose
inline constexpr const char* kMessageConfirm = "MSG_CONFIRM";        // mbot_message_received_t
inline constexpr const char* kPathRequest = "PATH_REQUEST";          // planner_request_t
inline constexpr const char* kExplorationStatus = "EXPLORATION_STATUS";  // exploration_status_t
inline constexpr const char* kTruePose = "TRUE_POSE";                // pose2D_t, ground truth

// Simulator only (botlab's own).
inline constexpr const char* kSimTeleport = "SIM_TELEPORT";          // pose2D_t: put the robot there
inline constexpr const char* kConeArray = "MBOT_CONE_ARRAY";         // mbot_cone_array_t
inline constexpr const char* kAprilTagArray = "MBOT_APRILTAG_ARRAY";  // mbot_apriltag_array_t

// Vision (botlab's own types, package botlab_msgs).
inline constexpr const char* kCameraFrame = "CAMERA_FRAME";          // camera_frame_t, JPEG + truth
inline constexpr const char* kVisionCones = "VISION_CONES";          // vision_cone_array_t

}  // namespace botlab::channels
