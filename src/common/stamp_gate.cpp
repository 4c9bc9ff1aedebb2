#include "common/stamp_gate.hpp"

#include <algorithm>
#include <cmath>

#include "common/time.hpp"

namespace botlab {

StampGate::StampGate(double max_jump_s, int confirmations)
    : max_jump_us_(max_jump_s * 1e6), confirmations_(std::max(1, confirmations)) {}

void StampGate::reset() {
  have_last_ = false;
  candidate_count_ = 0;
}

StampGate::Verdict StampGate::check(int64_t stamp_utime, int64_t arrival_utime) {
  // In double: INT64_MAX - INT64_MIN does not overflow, it is merely far.
  const double offset = span_us(arrival_utime, stamp_utime);
  if (!have_last_ || std::abs(offset - last_offset_) <= max_jump_us_) {
    last_offset_ = offset;
    have_last_ = true;
    candidate_count_ = 0;
    return Verdict::kAccept;
  }
  // Far from the stream: an outlier, unless it continues a run of far offsets that agree.
  if (candidate_count_ > 0 && std::abs(offset - candidate_offset_) <= max_jump_us_) {
    ++candidate_count_;
  } else {
    candidate_count_ = 1;
  }
  candidate_offset_ = offset;
  if (candidate_count_ >= confirmations_) {
    last_offset_ = offset;
    candidate_count_ = 0;
    ++jumps_;
    return Verdict::kJump;
  }
  ++rejected_;
  return Verdict::kReject;
}

}  // namespace botlab
