#pragma once
// Guards a time-ordered stream against clock jumps. A stamp implausibly far (more than
// max_jump_us either way) from the last accepted one is an outlier and rejected, so one message
// stamped 10 s, 1 h or INT64_MAX ahead cannot hold the stream's buffers hostage. When
// `confirmations` consecutive far stamps agree with each other (a real new time base: a reset
// Pico clock, a new timesync, a restarted producer), the gate reports a jump and follows them; the
// caller then clears its buffers.
#include <cstdint>

namespace botlab {

class StampGate {
 public:
  enum class Verdict { kAccept, kReject, kJump };

  explicit StampGate(double max_jump_s = 5.0, int confirmations = 3);

  /// kAccept: in line with the stream. kReject: an outlier, drop the message. kJump: the stream
  /// moved to a new time base with this stamp; clear buffers, then use the message.
  Verdict check(int64_t utime);
  void reset();

  int64_t rejected() const { return rejected_; }
  int64_t jumps() const { return jumps_; }

 private:
  double max_jump_us_;
  int confirmations_;
  bool have_last_ = false;
  int64_t last_ = 0;
  int64_t candidate_last_ = 0;  // the newest of the far stamps that agree so far
  int candidate_count_ = 0;
  int64_t rejected_ = 0;
  int64_t jumps_ = 0;
};

}  // namespace botlab
