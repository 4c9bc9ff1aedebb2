#pragma once
// A serial device opened the way the MBot's USB CDC port is used: raw 8N1, no flow control,
// non-blocking. And the pseudo-terminal the firmware emulator exposes in its place.
#include <sys/types.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace botlab::firmware {

class SerialPort {
 public:
  SerialPort() = default;
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;
  ~SerialPort() { close(); }

  /// Opens and configures; on failure returns false with the reason in `error`.
  bool open(const std::string& path, std::string& error);
  void close();
  bool is_open() const { return fd_ >= 0; }
  int fd() const { return fd_; }

  /// Non-blocking read: bytes read, 0 if none available, -1 on error or hang-up (then close()).
  ssize_t read_some(uint8_t* buf, std::size_t n);
  /// Writes all bytes, waiting up to timeout_ms for room; false on error or timeout.
  bool write_all(const uint8_t* data, std::size_t n, int timeout_ms = 100);

 private:
  int fd_ = -1;
};

/// Puts a tty into raw mode (cfmakeraw, 8N1, no flow control). Returns false on error.
bool make_raw(int fd);

/// A pseudo-terminal: the master side for the emulator, the slave path for the host. The slave
/// is held open (raw) so the line survives the host closing and reopening it.
class PseudoTerminal {
 public:
  PseudoTerminal() = default;
  PseudoTerminal(const PseudoTerminal&) = delete;
  PseudoTerminal& operator=(const PseudoTerminal&) = delete;
  ~PseudoTerminal();

  bool open(std::string& error);
  int master_fd() const { return master_; }
  const std::string& slave_path() const { return slave_path_; }

 private:
  int master_ = -1;
  int slave_ = -1;
  std::string slave_path_;
};

}  // namespace botlab::firmware
