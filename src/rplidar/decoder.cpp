#include "rplidar/decoder.hpp"

#include <algorithm>
#include <array>

namespace botlab::rplidar {

void ResponseDecoder::reset() {
  state_ = State::kSeek;
  buf_.clear();
  skip_left_ = 0;
}

int ResponseDecoder::descriptor_in_window() const {
  static const std::array<std::array<uint8_t, kDescriptorBytes>, 3> known = {
      encode_descriptor(scan_descriptor()), encode_descriptor(info_descriptor()), encode_descriptor(health_descriptor())};
  for (std::size_t k = 1; k < kNodeBytes; ++k) {
    if (buf_[k] != kResponseSync1 || (k + 1 < buf_.size() && buf_[k + 1] != kResponseSync2)) continue;
    for (const auto& d : known) {
      std::size_t i = 0;
      while (i < kDescriptorBytes && k + i < buf_.size() && buf_[k + i] == d[i]) ++i;
      if (i == kDescriptorBytes) return static_cast<int>(k);
      if (k + i == buf_.size()) return kNeedMore;  // matches so far
    }
  }
  return 0;
}

void ResponseDecoder::feed(const uint8_t* data, std::size_t n, ResponseListener& listener) {
  for (std::size_t i = 0; i < n; ++i) {
    if (state_ == State::kSkip) {
      if (--skip_left_ == 0) state_ = State::kSeek;
      continue;
    }
    buf_.push_back(data[i]);
    process(listener);
  }
}

void ResponseDecoder::process(ResponseListener& listener) {
  for (;;) {
    switch (state_) {
      case State::kSkip:
        return;
      case State::kSeek: {
        // Drop bytes until the buffer starts with A5 5A, then wait for the whole descriptor.
        if (buf_.empty()) return;
        if (buf_[0] != kResponseSync1 || (buf_.size() >= 2 && buf_[1] != kResponseSync2)) {
          buf_.erase(buf_.begin());
          ++stats_.bytes_discarded;
          continue;
        }
        if (buf_.size() < kDescriptorBytes) return;
        const Descriptor d = *decode_descriptor(buf_.data());
        buf_.erase(buf_.begin(), buf_.begin() + kDescriptorBytes);
        current_ = d;
        const auto type = static_cast<ResponseType>(d.type);
        if (type == ResponseType::kScan && d.mode == SendMode::kMultiple && d.length == kNodeBytes) {
          ++stats_.descriptors;
          state_ = State::kScan;
          listener.on_scan_started();
        } else if ((type == ResponseType::kInfo && d.length == kInfoBytes && d.mode == SendMode::kSingle) ||
                   (type == ResponseType::kHealth && d.length == kHealthBytes && d.mode == SendMode::kSingle)) {
          ++stats_.descriptors;
          state_ = State::kSingle;
        } else {
          ++stats_.unknown_descriptors;
          // A single response of a sane size is skipped whole; anything else: seek again.
          if (d.mode == SendMode::kSingle && d.length > 0 && d.length <= 256) {
            const uint32_t have = static_cast<uint32_t>(std::min<std::size_t>(buf_.size(), d.length));
            buf_.erase(buf_.begin(), buf_.begin() + have);
            stats_.bytes_discarded += have;
            if (have < d.length) {
              skip_left_ = d.length - have;
              stats_.bytes_discarded += skip_left_;
              state_ = State::kSkip;
              return;
            }
          }
        }
        continue;
      }
      case State::kSingle: {
        if (buf_.size() < current_.length) return;
        if (static_cast<ResponseType>(current_.type) == ResponseType::kInfo) {
          ++stats_.infos;
          listener.on_info(decode_info(buf_.data()));
        } else {
          ++stats_.healths;
          listener.on_health(decode_health(buf_.data()));
        }
        buf_.erase(buf_.begin(), buf_.begin() + current_.length);
        state_ = State::kSeek;
        continue;
      }
      case State::kScan: {
        if (buf_.size() >= 2 && buf_[0] == kResponseSync1 && buf_[1] == kResponseSync2) {
          state_ = State::kSeek;  // a new descriptor (never a valid node: 5A has check bit 0)
          continue;
        }
        if (buf_.size() < kNodeBytes) return;
        // A descriptor starting inside this window (a scan restarted after half a node) wins over
        // a node that happens to pass its check bits: wait until it is complete or ruled out.
        const int at = descriptor_in_window();
        if (at == kNeedMore) return;
        if (at > 0) {
          buf_.erase(buf_.begin(), buf_.begin() + at);
          stats_.resync_bytes += static_cast<uint64_t>(at);
          state_ = State::kSeek;
          continue;
        }
        if (const auto node = decode_node(buf_.data())) {
          buf_.erase(buf_.begin(), buf_.begin() + kNodeBytes);
          ++stats_.nodes;
          listener.on_node(*node);
        } else {
          buf_.erase(buf_.begin());
          ++stats_.resync_bytes;
        }
        continue;
      }
    }
  }
}

void RequestDecoder::feed(const uint8_t* data, std::size_t n, std::vector<Request>& out) {
  for (std::size_t i = 0; i < n; ++i) {
    buf_.push_back(data[i]);
    for (;;) {
      if (buf_.empty()) break;
      if (buf_[0] != kRequestSync) {
        buf_.erase(buf_.begin());
        ++stats_.bytes_discarded;
        continue;
      }
      if (buf_.size() < 2) break;
      const uint8_t cmd = buf_[1];
      if ((cmd & 0x80) == 0) {
        out.push_back(Request{cmd, {}});
        ++stats_.requests;
        buf_.erase(buf_.begin(), buf_.begin() + 2);
        continue;
      }
      if (buf_.size() < 3) break;
      const std::size_t size = buf_[2];
      if (buf_.size() < 4 + size) break;
      uint8_t x = 0;
      for (std::size_t k = 0; k < 3 + size; ++k) x ^= buf_[k];
      if (x != buf_[3 + size]) {
        ++stats_.bad_checksums;
        buf_.erase(buf_.begin());
        ++stats_.bytes_discarded;
        continue;
      }
      out.push_back(Request{cmd, std::vector<uint8_t>(buf_.begin() + 3, buf_.begin() + 3 + static_cast<long>(size))});
      ++stats_.requests;
      buf_.erase(buf_.begin(), buf_.begin() + static_cast<long>(4 + size));
    }
  }
}

}  // namespace botlab::rplidar
