#include "sim/pty.hpp"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace botlab::sim {

namespace {
std::string errno_text() { return std::strerror(errno); }
}  // namespace

PseudoTerminal::PseudoTerminal(const std::string& link_path) {
  master_ = posix_openpt(O_RDWR | O_NOCTTY);
  if (master_ < 0) throw PtyError("posix_openpt failed: " + errno_text());
  if (grantpt(master_) != 0 || unlockpt(master_) != 0) {
    close(master_);
    throw PtyError("grantpt/unlockpt failed: " + errno_text());
  }
  const char* name = ptsname(master_);
  if (name == nullptr) {
    close(master_);
    throw PtyError("ptsname failed: " + errno_text());
  }
  slave_path_ = name;
  slave_keepalive_ = open(name, O_RDWR | O_NOCTTY);
  if (slave_keepalive_ >= 0) {
    termios tio{};
    if (tcgetattr(slave_keepalive_, &tio) == 0) {
      cfmakeraw(&tio);
      tcsetattr(slave_keepalive_, TCSANOW, &tio);
    }
  }
  const int flags = fcntl(master_, F_GETFL);
  fcntl(master_, F_SETFL, flags | O_NONBLOCK);
  if (!link_path.empty()) {
    std::error_code ec;
    if (std::filesystem::is_symlink(link_path, ec)) std::filesystem::remove(link_path, ec);
    std::filesystem::create_symlink(slave_path_, link_path, ec);
    if (ec) {
      close(master_);
      if (slave_keepalive_ >= 0) close(slave_keepalive_);
      throw PtyError("cannot create symlink '" + link_path + "' -> " + slave_path_ + ": " + ec.message());
    }
    link_path_ = link_path;
  }
}

PseudoTerminal::~PseudoTerminal() {
  if (!link_path_.empty()) {
    std::error_code ec;
    std::filesystem::remove(link_path_, ec);
  }
  if (slave_keepalive_ >= 0) close(slave_keepalive_);
  if (master_ >= 0) close(master_);
}

std::size_t PseudoTerminal::read_some(uint8_t* out, std::size_t n) {
  const ssize_t got = ::read(master_, out, n);
  return got > 0 ? static_cast<std::size_t>(got) : 0;
}

void PseudoTerminal::write_all(const uint8_t* data, std::size_t n) {
  std::size_t done = 0;
  while (done < n) {
    const ssize_t w = ::write(master_, data + done, n - done);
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
