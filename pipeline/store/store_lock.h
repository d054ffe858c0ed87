#pragma once
// One writer per store: an advisory lock (flock) on `<store>.lock` beside the
// store, held by `windbob run` for the whole campaign and by a stage executable
// run on its own. The stages a driver runs in its worker threads share its
// lock (they run in its process). The lock file names its holder (pid and
// command line), so a second writer can say whom it waits for. The kernel
// drops the lock when its holder exits, however it exits (kill -9 too), so a
// stale lock file never blocks anyone.

#include <functional>
#include <string>

namespace windbob::store {

class StoreLock {
 public:
  // Called once, when another process holds the lock, with a line naming it
  // (e.g. "pid 1234 (windbob run c/manifest.json)"); the call then waits.
  using BusyFn = std::function<void(const std::string& holder)>;

  // Takes the lock of the store at store_path, waiting while another process
  // holds it. Throws StoreError naming the lock file when it cannot be created
  // or locked (e.g. a read-only folder).
  static StoreLock acquire(const std::string& store_path, const BusyFn& on_busy = {});
  // Like acquire, but throws StoreError naming the holder instead of waiting.
  static StoreLock try_acquire(const std::string& store_path);

  StoreLock(StoreLock&& o) noexcept;
  StoreLock& operator=(StoreLock&&) = delete;
  StoreLock(const StoreLock&) = delete;
  ~StoreLock();  // releases the lock (the file stays: removing it would race)

  static std::string lock_path(const std::string& store_path) { return store_path + ".lock"; }
  // The holder line a lock file names, or "" when none (read without locking).
  static std::string holder_of(const std::string& store_path);

 private:
  explicit StoreLock(int fd) : fd_(fd) {}
  static StoreLock take(const std::string& store_path, bool wait, const BusyFn& on_busy);
  int fd_ = -1;
};

}  // namespace windbob::store
