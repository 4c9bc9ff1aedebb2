#pragma once
// Streaming decoders for the RPLidar A1 line (docs/protocol.md), I/O-free, any chunking.
//
// ResponseDecoder (the driver's side) finds a response descriptor A5 5A, then reads one info or
// health response, or the scan's endless stream of 5-byte nodes. A node whose check bits fail is
// not trusted: the decoder drops one byte and tries the next window (resync), counting the
// dropped bytes. A descriptor inside the node stream (a restarted scan) is recognised because its
// first two bytes never pass as a node. Nothing it is fed can make it fail; bad input is counted.
//
// RequestDecoder (the emulated lidar's side) reads A5 <cmd> [size payload checksum] requests.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "rplidar/protocol.hpp"

namespace botlab::rplidar {

struct ResponseStats {
  uint64_t descriptors = 0;          // recognised descriptors
  uint64_t unknown_descriptors = 0;  // descriptors of a type or size the driver does not use
  uint64_t nodes = 0;                // nodes with good check bits
  uint64_t infos = 0;
  uint64_t healths = 0;
  uint64_t bytes_discarded = 0;      // bytes outside any response (before a descriptor)
  uint64_t resync_bytes = 0;         // bytes dropped inside the scan stream (failed check bits)
  uint64_t bad_windows() const { return resync_bytes; }
};

class ResponseListener {
 public:
  virtual ~ResponseListener() = default;
  virtual void on_node(const RawNode&) {}
  virtual void on_info(const DeviceInfo&) {}
  virtual void on_health(const Health&) {}
  virtual void on_scan_started() {}
};

class ResponseDecoder {
 public:
  void feed(const uint8_t* data, std::size_t n, ResponseListener& listener);
  /// Forget any partial response (the driver sent a new request and flushed the line).
  void reset();
  const ResponseStats& stats() const { return stats_; }
  bool in_scan() const { return state_ == State::kScan; }

 private:
  enum class State { kSeek, kSingle, kSkip, kScan };
  void process(ResponseListener& listener);
  static constexpr int kNeedMore = -1;
  /// Offset (1..4) of a complete known descriptor in the current node window, 0 if none,
  /// kNeedMore if one may still be arriving.
  int descriptor_in_window() const;
  State state_ = State::kSeek;
  Descriptor current_{};
  std::vector<uint8_t> buf_;
  uint32_t skip_left_ = 0;
  ResponseStats stats_;
};

struct Request {
  uint8_t command = 0;
  std::vector<uint8_t> payload;
};

struct RequestStats {
  uint64_t requests = 0;
  uint64_t bytes_discarded = 0;  // bytes that do not start a request
  uint64_t bad_checksums = 0;
};

class RequestDecoder {
 public:
  /// Appends the complete requests found in the bytes to `out`.
  void feed(const uint8_t* data, std::size_t n, std::vector<Request>& out);
  const RequestStats& stats() const { return stats_; }

 private:
  std::vector<uint8_t> buf_;
  RequestStats stats_;
};

}  // namespace botlab::rplidar
