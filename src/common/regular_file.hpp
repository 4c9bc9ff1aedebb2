#pragma once
// Reading input files safely: only regular files are opened (a device such as /dev/zero or
// /dev/urandom would never end, a FIFO would block the open), the type is checked before opening
// and again on the open descriptor, and the file's size is known before anything is read, so a
// caller can compare what a header announces with what the file holds.
#include <cstdint>
#include <stdexcept>
#include <string>

namespace botlab {

class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class RegularFile {
 public:
  /// Throws FileError naming the path if it does not exist, is not a regular file or cannot be
  /// opened. Never blocks (O_NONBLOCK).
  explicit RegularFile(const std::string& path);
  ~RegularFile();
  RegularFile(const RegularFile&) = delete;
  RegularFile& operator=(const RegularFile&) = delete;

  int64_t size() const { return size_; }
  /// Up to n bytes from offset (fewer at the end of the file). Throws FileError on a read error.
  std::string read(int64_t offset, std::size_t n) const;

 private:
  std::string path_;
  int fd_ = -1;
  int64_t size_ = 0;
};

/// The whole file; throws FileError if it is not a regular file or is larger than max_bytes.
std::string read_regular_file(const std::string& path, int64_t max_bytes);

}  // namespace botlab
