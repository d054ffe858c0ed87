#pragma once
// Files for the video tests: a scratch folder, damaged copies, garbage.

#include <string>

#include "tests/support/scratch_dir.h"

namespace windbob::video::testing {

using test_support::ScratchDir;

// Copies the first `fraction` of a file's bytes to another file.
void truncate_copy(const std::string& from, const std::string& to, double fraction);
// Writes bytes that are no video at all.
void write_garbage(const std::string& path, size_t n_bytes, unsigned seed = 7);

}  // namespace windbob::video::testing
