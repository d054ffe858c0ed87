// Writes the report tests' synthetic store to a path, for looking at a report by
// hand: windbob_reports_test_store OUT.sqlite && windbob-report --store OUT.sqlite

#include <filesystem>
#include <iostream>

#include "reports/test_store.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: windbob_reports_test_store OUT.sqlite (must not exist)\n";
    return 2;
  }
  if (std::filesystem::exists(argv[1])) {
    std::cerr << argv[1] << ": exists already\n";
    return 1;
  }
  try {
    windbob::reports::testing::build_test_store(argv[1]);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
