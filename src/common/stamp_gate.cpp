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

StampGate::Verdict StampGate::check(int64_t utime) {
  if (!have_last_ || std::abs(span_us(last_, utime)) <= max_jump_us_) {
    last_ = have_last_ ? std::max(last_, utime) : utime;
    have_last_ = true;
    candidate_count_ = 0;
    return Verdict::kAccept;
  }
  // Far from the stream: an outlier, unless it continues a run of far stamps that agree.
  const double from_candidate = span_us(candidate_last_, utime);
  if (candidate_count_ > 0 && from_candidate >= 0.0 && from_candidate <= max_jump_us_) {
    ++candidate_count_;
  } else {
    candidate_count_ = 1;
  }
  candidate_last_ = utime;
  if (candidate_count_ >= confirmations_) {
    last_ = utime;
    candidate_count_ = 0;
    ++jumps_;
    return Verdict::kJump;
  }
  ++rejected_;
  return Verdict::kReject;
}

}  // namespace botlab
