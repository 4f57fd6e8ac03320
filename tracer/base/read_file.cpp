#include "tracer/base/read_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "tracer/base/error.h"

namespace tracer {
namespace {

std::string kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// Closes the descriptor on every path out.
struct Descriptor {
  int fd = -1;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::string system_reason(int error) { return std::strerror(error); }

bool is_regular_file(const std::string& path) {
  struct stat info {};
  return ::stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode);
}

std::string read_regular_file(const std::string& path, const char* what, size_t max_bytes) {
  if (path.empty()) throw InputError(std::string("empty path for the ") + what);
  // O_NONBLOCK: opening a FIFO with no writer would otherwise wait forever;
  // the type is checked on the open descriptor, so nothing can swap the
  // file between the check and the read.
  Descriptor file;
  file.fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (file.fd < 0) {
    const int error = errno;
    if (error == ENOENT) throw InputError(path + ": no such file");
    throw InputError(path + ": cannot open: " + system_reason(error));
  }
  struct stat info {};
  if (::fstat(file.fd, &info) != 0) throw InputError(path + ": " + system_reason(errno));
  if (!S_ISREG(info.st_mode))
    throw InputError(path + ": is " + kind_of(info.st_mode) + ", not a regular file");
  const size_t size = size_t(info.st_size);
  if (info.st_size < 0 || size > max_bytes)
    throw InputError(path + ": is " + std::to_string(info.st_size) + " bytes; a " + what +
                     " may be at most " + std::to_string(max_bytes));
  std::string bytes(size, '\0');
  size_t done = 0;
  while (done < size) {
    const ssize_t got = ::read(file.fd, bytes.data() + done, size - done);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) throw InputError(path + ": cannot read: " + system_reason(errno));
    if (got == 0) break;  // it shrank while we read: take what is there
    done += size_t(got);
  }
  bytes.resize(done);
  return bytes;
}

}  // namespace tracer
