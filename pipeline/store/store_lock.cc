#include "pipeline/store/store_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "pipeline/store/database.h"

namespace windbob::store {

namespace {

// This process's command line, arguments separated by spaces.
std::string own_command() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::string all((std::istreambuf_iterator<char>(in)), {}), out;
  for (char c : all) out += c == '\0' ? ' ' : c;
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out.empty() ? "unknown command" : out;
}

std::string describe(const std::string& holder) {
  return holder.empty() ? "another process (which did not say)" : holder;
}

[[noreturn]] void fail(const std::string& path, const std::string& what, int err) {
  throw StoreError(path + ": " + what + " (" + std::strerror(err) + ")");
}

}  // namespace

std::string StoreLock::holder_of(const std::string& store_path) {
  std::ifstream in(lock_path(store_path));
  std::string line;
  std::getline(in, line);
  return line;
}

StoreLock StoreLock::take(const std::string& store_path, bool wait, const BusyFn& on_busy) {
  const std::string path = lock_path(store_path);
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  if (fd < 0) fail(path, "cannot create the store's lock file", errno);
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    if (errno != EWOULDBLOCK) {
      const int err = errno;
      ::close(fd);
      fail(path, "cannot lock the store", err);
    }
    const std::string holder = describe(holder_of(store_path));
    if (!wait) {
      ::close(fd);
      throw StoreError(store_path + ": in use by " + holder + " (lock " + path + ")");
    }
    if (on_busy) on_busy(holder);
    int rc;
    while ((rc = ::flock(fd, LOCK_EX)) != 0 && errno == EINTR) {
    }
    if (rc != 0) {
      const int err = errno;
      ::close(fd);
      fail(path, "cannot lock the store", err);
    }
  }
  // Ours now: say who holds it. Only a courtesy to whoever waits next, so a
  // full disk does not stop the work here (the store's own writes report it).
  std::ostringstream who;
  who << "pid " << ::getpid() << " (" << own_command() << ")\n";
  const std::string s = who.str();
  if (::ftruncate(fd, 0) == 0) {
    [[maybe_unused]] const ssize_t n = ::pwrite(fd, s.data(), s.size(), 0);
  }
  return StoreLock(fd);
}

StoreLock StoreLock::acquire(const std::string& store_path, const BusyFn& on_busy) {
  return take(store_path, true, on_busy);
}

StoreLock StoreLock::try_acquire(const std::string& store_path) {
  return take(store_path, false, {});
}

StoreLock::StoreLock(StoreLock&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }

StoreLock::~StoreLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the only descriptor releases the flock
}

}  // namespace windbob::store
