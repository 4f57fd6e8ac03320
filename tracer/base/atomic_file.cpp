#include "tracer/base/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <random>

#include "tracer/base/error.h"
#include "tracer/base/read_file.h"

namespace tracer {
namespace {

std::atomic<WriteStep> injected_failure{WriteStep::none};

// True (with errno = ENOSPC) when a test asked this step to fail.
bool injected(WriteStep step) {
  WriteStep expected = step;
  if (!injected_failure.compare_exchange_strong(expected, WriteStep::none)) return false;
  errno = ENOSPC;
  return true;
}

// The temporary files in flight, for the signal handler: fixed slots, so the
// handler touches no allocator and no lock (only unlink, which is
// async-signal-safe).
constexpr size_t kSlots = 32;
constexpr size_t kSlotPath = 4096;
struct PartialFile {
  std::atomic<bool> claimed{false};    // a writer owns the slot
  std::atomic<bool> published{false};  // path is complete: the handler may unlink it
  char path[kSlotPath] = {};
};
std::array<PartialFile, kSlots> partial_files;

int register_partial(const std::string& path) {
  if (path.size() >= kSlotPath) return -1;
  for (size_t i = 0; i < kSlots; ++i) {
    PartialFile& slot = partial_files[i];
    bool expected = false;
    if (!slot.claimed.compare_exchange_strong(expected, true)) continue;
    std::memcpy(slot.path, path.c_str(), path.size() + 1);
    slot.published.store(true);
    return int(i);
  }
  return -1;  // more writes in flight than slots: that one is not cleaned on a signal
}

void unregister_partial(int slot) {
  if (slot < 0) return;
  partial_files[size_t(slot)].published.store(false);
  partial_files[size_t(slot)].claimed.store(false);
}

extern "C" void remove_partial_files_and_die(int signal_number) {
  for (PartialFile& slot : partial_files)
    if (slot.published.load()) ::unlink(slot.path);
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

[[noreturn]] void fail(const std::string& path, const char* what, const std::string& doing,
                       int error) {
  throw OutputError(path + ": cannot write " + what + ": " + doing + system_reason(error));
}

std::string folder_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

std::string name_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

bool write_all(int fd, std::string_view bytes) {
  size_t done = 0;
  while (done < bytes.size()) {
    if (injected(WriteStep::write)) return false;
    const ssize_t wrote = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (wrote < 0 && errno == EINTR) continue;
    if (wrote <= 0) {
      if (wrote == 0) errno = EIO;
      return false;
    }
    done += size_t(wrote);
  }
  return true;
}

// A character device or a FIFO with a reader: there is nothing to rename over.
void write_in_place(const std::string& path, std::string_view bytes, const char* what) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) {
    if (errno == ENXIO) throw OutputError(path + ": is a FIFO with no reader; nothing written");
    fail(path, what, "", errno);
  }
  // Back to blocking writes: a slow reader is waited for, not an error.
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  if (!write_all(fd, bytes)) {
    const int error = errno;
    ::close(fd);
    fail(path, what, "", error);
  }
  if (::close(fd) != 0 && errno != EINTR) fail(path, what, "", errno);
}

// Creates `folder/.NAME.XXXXXX.partial` exclusively, never through a link.
int create_temporary(const std::string& target, std::string& temporary) {
  std::random_device entropy;
  std::mt19937_64 random(uint64_t(entropy()) << 32 ^ uint64_t(::getpid()));
  const std::string prefix = folder_of(target) + "/." + name_of(target) + ".";
  for (int attempt = 0; attempt < 64; ++attempt) {
    char suffix[32];
    std::snprintf(suffix, sizeof suffix, "%012llx.partial",
                  static_cast<unsigned long long>(random() & 0xffffffffffffULL));
    temporary = prefix + suffix;
    if (injected(WriteStep::create)) return -1;
    // 0666 less the umask, as any new file; a replaced file's mode is set below.
    const int fd =
        ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd >= 0 || errno != EEXIST) return fd;
  }
  errno = EEXIST;
  return -1;
}

}  // namespace

void fail_next_atomic_write_at(WriteStep step) { injected_failure.store(step); }

void remove_partial_files_on_signal() {
  for (int signal_number : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) {
    struct sigaction current {};
    if (::sigaction(signal_number, nullptr, &current) != 0) continue;
    if (current.sa_handler == SIG_IGN) continue;  // e.g. nohup: stay ignored
    struct sigaction action {};
    action.sa_handler = remove_partial_files_and_die;
    sigemptyset(&action.sa_mask);
    ::sigaction(signal_number, &action, nullptr);
  }
}

void write_file_atomically(const std::string& path, std::string_view bytes, const char* what) {
  if (path.empty()) throw OutputError(std::string("empty output path for the ") + what);
  std::string target = path;
  struct stat link_info {};
  if (::lstat(path.c_str(), &link_info) == 0 && S_ISLNK(link_info.st_mode)) {
    // Replace what the link points at, and keep the link.
    char* resolved = ::realpath(path.c_str(), nullptr);
    if (!resolved) {
      if (errno == ENOENT) throw OutputError(path + ": is a symbolic link to nothing; not written");
      fail(path, what, "", errno);
    }
    target = resolved;
    std::free(resolved);
  }
  struct stat info {};
  const bool exists = ::stat(target.c_str(), &info) == 0;
  if (!exists && errno != ENOENT) fail(path, what, "", errno);
  if (exists && !S_ISREG(info.st_mode)) {
    if (S_ISCHR(info.st_mode) || S_ISFIFO(info.st_mode)) return write_in_place(path, bytes, what);
    const char* kind = S_ISDIR(info.st_mode)   ? "a directory"
                       : S_ISBLK(info.st_mode) ? "a block device"
                                               : "not a regular file";
    throw OutputError(path + ": is " + std::string(kind) + "; not written");
  }

  std::string temporary;
  const int fd = create_temporary(target, temporary);
  if (fd < 0) fail(path, what, "", errno);
  const int slot = register_partial(temporary);
  const auto abandon = [&](const char* doing) {
    const int error = errno;
    ::unlink(temporary.c_str());
    unregister_partial(slot);
    fail(path, what, doing, error);
  };
  if (exists) {
    // The replaced file keeps its mode (and, for root, its owner).
    if (::fchmod(fd, info.st_mode & 07777) != 0) {
      ::close(fd);
      abandon("");
    }
    if (::fchown(fd, info.st_uid, info.st_gid) != 0) {
      // Not the owner: the new file is ours, as any file we create.
    }
  }
  if (!write_all(fd, bytes)) {
    ::close(fd);
    abandon("");
  }
  if (injected(WriteStep::sync) || ::fsync(fd) != 0) {
    ::close(fd);
    abandon("fsync: ");
  }
  const bool injected_close = injected(WriteStep::close);  // errno survives a close that works
  if (::close(fd) != 0 || injected_close) abandon("close: ");
  if (injected(WriteStep::rename) || ::rename(temporary.c_str(), target.c_str()) != 0)
    abandon("rename: ");
  unregister_partial(slot);
  // The rename itself reaches the disk with the folder's entry.
  const int folder = ::open(folder_of(target).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (folder >= 0) {
    ::fsync(folder);
    ::close(folder);
  }
}

}  // namespace tracer
