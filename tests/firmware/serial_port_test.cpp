// SerialPort on the emulator's PseudoTerminal, in-process: raw bytes both ways (0xFF, 0x00, CR,
// ^C and ^S pass untouched), and a hang-up is reported as an error, not as silence.
#include <gtest/gtest.h>

#include <poll.h>
#include <unistd.h>

#include <memory>
#include <vector>

#include "firmware/host/serial_port.hpp"

using namespace botlab::firmware;

namespace {
std::vector<uint8_t> read_n(int fd, std::size_t n, int timeout_ms) {
  std::vector<uint8_t> got;
  while (got.size() < n) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) <= 0) break;
    uint8_t buf[256];
    const ssize_t r = ::read(fd, buf, sizeof buf);
    if (r <= 0) break;
    got.insert(got.end(), buf, buf + r);
  }
  return got;
}
}  // namespace

TEST(SerialPort, RawBytesBothWaysOverThePty) {
  auto pty = std::make_unique<PseudoTerminal>();
  std::string error;
  ASSERT_TRUE(pty->open(error)) << error;
  SerialPort port;
  ASSERT_TRUE(port.open(pty->slave_path(), error)) << error;
  std::vector<uint8_t> bytes;
  for (int i = 0; i < 256; ++i) bytes.push_back(static_cast<uint8_t>(i));
  // host -> board
  ASSERT_TRUE(port.write_all(bytes.data(), bytes.size()));
  EXPECT_EQ(read_n(pty->master_fd(), bytes.size(), 2000), bytes);
  // board -> host
  ASSERT_EQ(::write(pty->master_fd(), bytes.data(), bytes.size()), 256);
  std::vector<uint8_t> got;
  for (int tries = 0; tries < 200 && got.size() < bytes.size(); ++tries) {
    pollfd p{port.fd(), POLLIN, 0};
    ::poll(&p, 1, 10);
    uint8_t buf[512];
    const ssize_t r = port.read_some(buf, sizeof buf);
    ASSERT_GE(r, 0);
    got.insert(got.end(), buf, buf + r);
  }
  EXPECT_EQ(got, bytes);
  // Nothing waiting: 0, not an error.
  uint8_t buf[16];
  EXPECT_EQ(port.read_some(buf, sizeof buf), 0);
  // Unplug: the board side goes away.
  pty.reset();
  pollfd p{port.fd(), POLLIN, 0};
  ::poll(&p, 1, 1000);
  EXPECT_EQ(port.read_some(buf, sizeof buf), -1);
}

TEST(SerialPort, MissingDeviceSaysWhy) {
  SerialPort port;
  std::string error;
  EXPECT_FALSE(port.open("/dev/botlab_no_such_device", error));
  EXPECT_NE(error.find("/dev/botlab_no_such_device"), std::string::npos);
  EXPECT_FALSE(port.is_open());
  uint8_t b = 0;
  EXPECT_EQ(port.read_some(&b, 1), -1);
  EXPECT_FALSE(port.write_all(&b, 1));
}
