#pragma once
// A pseudo-terminal for the emulated Pico: the simulator holds the master side; the slave
// (/dev/pts/N, optionally also reachable through a symlink such as /tmp/mbot_lcm) is what
// mbot_lcm_serial opens as if it were /dev/mbot_lcm. Raw 8N1, non-blocking master.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "firmware/host/serial_port.hpp"

namespace botlab::sim {

class PtyError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class PseudoTerminal {
 public:
  /// Opens the pair; `link_path` (if not empty) becomes a symlink to the slave, replacing an
  /// existing symlink. Throws PtyError.
  explicit PseudoTerminal(const std::string& link_path = "");
  ~PseudoTerminal();
  PseudoTerminal(const PseudoTerminal&) = delete;
  PseudoTerminal& operator=(const PseudoTerminal&) = delete;

  const std::string& slave_path() const { return pty_.slave_path(); }
  /// Reads what the host wrote, up to n bytes; 0 when nothing is waiting.
  std::size_t read_some(uint8_t* out, std::size_t n);
  /// Writes to the host; bytes the host does not take (its buffer is full) are dropped and
  /// counted, as a USB CDC link with nobody reading loses them.
  void write_all(const uint8_t* data, std::size_t n);
  uint64_t bytes_dropped() const { return dropped_; }

 private:
  firmware::PseudoTerminal pty_;  // holds the slave open so the host can close and reopen it
  std::string link_path_;
  uint64_t dropped_ = 0;
};

}  // namespace botlab::sim
