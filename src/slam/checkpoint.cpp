#include "slam/checkpoint.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "common/map_file.hpp"
#include "common/regular_file.hpp"

namespace botlab::slam {

namespace {
constexpr const char* kMagic = "botlab-slam-checkpoint 1";
constexpr int64_t kMaxBytes = int64_t{1} << 31;

void write_all(int fd, const std::string& data, const std::string& path) {
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t w = ::write(fd, data.data() + done, data.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) throw CheckpointError(path + ": write failed (" + std::strerror(errno) + ")");
    done += static_cast<std::size_t>(w);
  }
}
}  // namespace

std::string checkpoint_path(const std::string& dir) { return (std::filesystem::path(dir) / "slam_checkpoint.txt").string(); }

void save_checkpoint(const std::string& dir, const Checkpoint& c) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::string path = checkpoint_path(dir);
  const std::string tmp = path + ".tmp";
  char line[256];
  std::snprintf(line, sizeof line, "%s %lld %.9g %.9g %.9g %.9g %.9g %.9g\n", kMagic, static_cast<long long>(c.pose.utime),
                c.pose.pose.x, c.pose.pose.y, c.pose.pose.theta, c.odometry.x, c.odometry.y, c.odometry.theta);
  const std::string data = std::string(line) + map_to_text(c.map);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw CheckpointError(tmp + ": cannot create (" + std::strerror(errno) + ")");
  try {
    write_all(fd, data, tmp);
    if (::fsync(fd) != 0) throw CheckpointError(tmp + ": fsync failed (" + std::strerror(errno) + ")");
  } catch (...) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  ::close(fd);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    ::unlink(tmp.c_str());
    throw CheckpointError(path + ": rename failed (" + std::strerror(errno) + ")");
  }
}

std::optional<Checkpoint> load_checkpoint(const std::string& dir) {
  const std::string path = checkpoint_path(dir);
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return std::nullopt;
  std::string text;
  try {
    text = read_regular_file(path, kMaxBytes);
  } catch (const FileError& e) {
    throw CheckpointError(e.what());
  }
  const std::size_t eol = text.find('\n');
  if (eol == std::string::npos || text.compare(0, std::strlen(kMagic), kMagic) != 0) {
    throw CheckpointError(path + ": not a SLAM checkpoint");
  }
  std::istringstream head(text.substr(std::strlen(kMagic), eol - std::strlen(kMagic)));
  Checkpoint c;
  long long utime = 0;
  if (!(head >> utime >> c.pose.pose.x >> c.pose.pose.y >> c.pose.pose.theta >> c.odometry.x >> c.odometry.y >>
        c.odometry.theta) ||
      !std::isfinite(c.pose.pose.x + c.pose.pose.y + c.pose.pose.theta + c.odometry.x + c.odometry.y + c.odometry.theta)) {
    throw CheckpointError(path + ": malformed pose line");
  }
  c.pose.utime = utime;
  try {
    c.map = parse_map_text(text.substr(eol + 1), path);
  } catch (const MapFileError& e) {
    throw CheckpointError(e.what());
  }
  return c;
}

}  // namespace botlab::slam
