// src/core/input.cpp — regular files only, read with a bound; the budgets every loader checks.
#include "shadelab/core/input.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <mutex>

#include "shadelab/core/error.hpp"

namespace shadelab {
namespace {

std::mutex limits_mutex;
InputLimits limits;

// What a non-regular file is, in a user's words.
const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string with_units(std::uint64_t bytes) {
  if (bytes >= (std::uint64_t{1} << 30) && bytes % (std::uint64_t{1} << 30) == 0) return std::to_string(bytes >> 30) + " GiB";
  if (bytes >= (std::uint64_t{1} << 20) && bytes % (std::uint64_t{1} << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  return std::to_string(bytes) + " bytes";
}

std::uint64_t check_status(const std::string& path, const struct stat& status, std::uint64_t max_bytes) {
  if (!S_ISREG(status.st_mode))
    throw InputError(path, "", std::string("expected a regular file, but this is ") + kind_of(status.st_mode));
  const auto size = static_cast<std::uint64_t>(status.st_size);
  if (size > max_bytes)
    throw InputError(path, "", "the file has " + std::to_string(size) + " bytes, over the limit of " + with_units(max_bytes) +
                                   " (raise it with --max-file-bytes)");
  return size;
}

[[noreturn]] void cannot_open(const std::string& path, int error) {
  if (error == ENOENT) throw InputError(path, "", "no such file");
  throw InputError(path, "", std::string("cannot open the file: ") + std::strerror(error));
}

}  // namespace

InputLimits input_limits() {
  std::lock_guard lock(limits_mutex);
  return limits;
}

void set_input_limits(const InputLimits& new_limits) {
  std::lock_guard lock(limits_mutex);
  limits = new_limits;
}

void check_budget(const std::string& file, std::string_view what, std::uint64_t needed, std::uint64_t limit,
                  std::string_view flag) {
  if (needed <= limit) return;
  throw InputError(file, "", std::string(what) + " needs " + std::to_string(needed) + ", over the limit of " +
                                 std::to_string(limit) + " (raise it with " + std::string(flag) + ")");
}

std::uint64_t check_input_file(const std::string& path, std::uint64_t max_bytes) {
  struct stat status {};
  if (::stat(path.c_str(), &status) != 0) cannot_open(path, errno);
  return check_status(path, status, max_bytes);
}

std::string read_input_file(const std::string& path, std::uint64_t max_bytes) {
  // O_NONBLOCK: opening a FIFO with no writer would otherwise wait for one for ever.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) cannot_open(path, errno);
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat status {};
  if (::fstat(fd, &status) != 0) cannot_open(path, errno);
  const std::uint64_t size = check_status(path, status, max_bytes);
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  // Read what fstat promised, and no more: a file that grows meanwhile is read as it was.
  std::string bytes(static_cast<std::size_t>(size), '\0');
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::read(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(path, "", std::string("cannot read the file: ") + std::strerror(errno));
    if (n == 0) break;  // it shrank while being read
    done += static_cast<std::size_t>(n);
  }
  bytes.resize(done);
  return bytes;
}

}  // namespace shadelab
