#pragma once
// Why a write under a folder may have failed, in words a user can act on: the
// file system is mounted read-only, or the disk is (all but) full. SQLite
// reports both as "disk I/O error" or "attempt to write a readonly database"
// at best; the store's errors and the report's append this.

#include <string>

namespace windbob::store {

// Below this much free space a failed write is blamed on a full disk.
constexpr unsigned long long kFullDiskBytes = 1ull << 20;

// " (its file system is read-only)", " (the disk holding it is full: 12 kB
// free)", or "" when neither applies, for the folder holding `path` (or
// `path` itself when it is a folder).
std::string storage_problem(const std::string& path);

}  // namespace windbob::store
