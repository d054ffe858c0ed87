// The store's writer lock between processes: a child holds it, the parent is
// refused (naming the child's pid) or waits until the child lets go.

#include "pipeline/store/store_lock.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "pipeline/store/database.h"
#include "tests/support/scratch_dir.h"

namespace windbob::store {
namespace {

namespace fs = std::filesystem;

TEST(StoreLock, ASecondProcessIsToldWhoHoldsItAndWaitsForIt) {
  const test_support::ScratchDir scratch;
  const fs::path& dir = scratch.path();
  const std::string store = (dir / "s.sqlite").string();
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const auto hold = std::chrono::milliseconds(600);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const StoreLock lock = StoreLock::acquire(store);
    const char c = 'x';
    if (::write(ready[1], &c, 1) != 1) ::_exit(2);
    std::this_thread::sleep_for(hold);
    ::_exit(0);  // exiting releases the lock
  }
  char c;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  try {
    StoreLock::try_acquire(store);
    ADD_FAILURE() << "the lock was taken twice";
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("in use by pid " + std::to_string(child)),
              std::string::npos)
        << e.what();
  }
  EXPECT_NE(StoreLock::holder_of(store).find("pid " + std::to_string(child)), std::string::npos);
  std::string told;
  const auto t0 = std::chrono::steady_clock::now();
  {
    const StoreLock lock =
        StoreLock::acquire(store, [&](const std::string& holder) { told = holder; });
    const double waited_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_GT(waited_s, 0.3);  // it waited for the child, which held it 0.6 s
    EXPECT_NE(told.find("pid " + std::to_string(child)), std::string::npos) << told;
    EXPECT_NE(StoreLock::holder_of(store).find("pid " + std::to_string(::getpid())),
              std::string::npos);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  // Released: taken again at once.
  EXPECT_NO_THROW(StoreLock::try_acquire(store));
}

TEST(StoreLock, AFolderThatCannotHoldTheLockFileIsNamed) {
  try {
    StoreLock::acquire("/nonexistent-folder/s.sqlite");
    ADD_FAILURE() << "locked a store in a folder that does not exist";
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-folder/s.sqlite.lock"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace windbob::store
