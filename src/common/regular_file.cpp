#include "common/regular_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace botlab {

namespace {
std::string why() { return std::strerror(errno); }
}  // namespace

RegularFile::RegularFile(const std::string& path) : path_(path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw FileError(path + ": cannot open (" + why() + ")");
  if (!S_ISREG(st.st_mode)) throw FileError(path + ": not a regular file");
  fd_ = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd_ < 0) throw FileError(path + ": cannot open (" + why() + ")");
  // The path may have been replaced between stat and open: check what was opened.
  if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd_);
    fd_ = -1;
    throw FileError(path + ": not a regular file");
  }
  size_ = static_cast<int64_t>(st.st_size);
}

RegularFile::~RegularFile() {
  if (fd_ >= 0) ::close(fd_);
}

std::string RegularFile::read(int64_t offset, std::size_t n) const {
  std::string out(n, '\0');
  std::size_t got = 0;
  while (got < n) {
    const ssize_t r = ::pread(fd_, out.data() + got, n - got, static_cast<off_t>(offset + static_cast<int64_t>(got)));
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) throw FileError(path_ + ": read failed (" + why() + ")");
    if (r == 0) break;
    got += static_cast<std::size_t>(r);
  }
  out.resize(got);
  return out;
}

std::string read_regular_file(const std::string& path, int64_t max_bytes) {
  const RegularFile f(path);
  if (f.size() > max_bytes) {
    throw FileError(path + ": " + std::to_string(f.size()) + " bytes, more than the limit of " +
                    std::to_string(max_bytes));
  }
  return f.read(0, static_cast<std::size_t>(f.size()));
}

}  // namespace botlab
