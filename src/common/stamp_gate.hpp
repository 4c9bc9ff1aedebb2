#pragma once
// Guards a stream against clock jumps. Each message is judged by its offset: its stamp minus
// the time it arrived (the host clock when live, the log's event time in a replay). A gap in the
// data moves stamp and arrival together, so the offset stays put however sparse the stream is; a
// clock fault moves only the stamp. An offset implausibly far (more than max_jump_s either way)
// from the last accepted one is an outlier and rejected, so one message stamped 10 s, 1 h or
// INT64_MAX ahead cannot hold the stream's buffers hostage. When `confirmations` consecutive far
// offsets agree with each other (a real new time base: a reset Pico clock, a new timesync, a
// restarted producer), the gate reports a jump and follows them; the caller then clears its
// buffers.
#include <cstdint>

namespace botlab {

class StampGate {
 public:
  enum class Verdict { kAccept, kReject, kJump };

  explicit StampGate(double max_jump_s = 5.0, int confirmations = 3);

  /// kAccept: in line with the stream. kReject: an outlier, drop the message. kJump: the stream
  /// moved to a new time base with this stamp; clear buffers, then use the message.
  Verdict check(int64_t stamp_utime, int64_t arrival_utime);
  void reset();

  int64_t rejected() const { return rejected_; }
  int64_t jumps() const { return jumps_; }

 private:
  double max_jump_us_;
  int confirmations_;
  bool have_last_ = false;
  double last_offset_ = 0.0;       // µs, stamp - arrival of the last accepted message
  double candidate_offset_ = 0.0;  // the newest of the far offsets that agree so far
  int candidate_count_ = 0;
  int64_t rejected_ = 0;
  int64_t jumps_ = 0;
};

}  // namespace botlab
