#include "sim/pty.hpp"

#include <unistd.h>

#include <cerrno>
#include <filesystem>

namespace botlab::sim {

PseudoTerminal::PseudoTerminal(const std::string& link_path) {
  // Opening the pair, the raw slave kept open and the non-blocking master are the firmware
  // emulator's (firmware/host/serial_port.hpp); this adds the symlink and the byte I/O.
  std::string error;
  if (!pty_.open(error)) throw PtyError(error);
  if (!link_path.empty()) {
    std::error_code ec;
    if (std::filesystem::is_symlink(link_path, ec)) std::filesystem::remove(link_path, ec);
    std::filesystem::create_symlink(pty_.slave_path(), link_path, ec);
    if (ec) {
      throw PtyError("cannot create symlink '" + link_path + "' -> " + pty_.slave_path() + ": " + ec.message());
    }
    link_path_ = link_path;
  }
}

PseudoTerminal::~PseudoTerminal() {
  if (!link_path_.empty()) {
    std::error_code ec;
    std::filesystem::remove(link_path_, ec);
  }
}

std::size_t PseudoTerminal::read_some(uint8_t* out, std::size_t n) {
  const ssize_t got = ::read(pty_.master_fd(), out, n);
  return got > 0 ? static_cast<std::size_t>(got) : 0;
}

void PseudoTerminal::write_all(const uint8_t* data, std::size_t n) {
  std::size_t done = 0;
  while (done < n) {
    const ssize_t w = ::write(pty_.master_fd(), data + done, n - done);
    if (w > 0) {
      done += static_cast<std::size_t>(w);
    } else if (w < 0 && errno == EINTR) {
      continue;
    } else {
      dropped_ += n - done;
      return;
    }
  }
}

}  // namespace botlab::sim
