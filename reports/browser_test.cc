// A real browser opens the report from disk: headless Chromium loads index.html
// with network features off, the page's own script counts the images that
// loaded (naturalWidth > 0), and a screenshot is taken.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "reports/report.h"
#include "reports/test_store.h"

namespace windbob::reports {
namespace {

namespace fs = std::filesystem;

std::string run_capture(const std::string& command) {
  std::string out;
  FILE* p = ::popen(command.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  for (size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  ::pclose(p);
  return out;
}

std::string chromium_command(const fs::path& profile) {
  return "chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
         "--disable-background-networking --disable-component-update --disable-sync "
         "--virtual-time-budget=10000 --user-data-dir='" +
         profile.string() + "'";
}

TEST(Browser, ChromiumLoadsEveryImageOfTheReportFromDisk) {
  if (std::getenv("WINDBOB_NO_BROWSER") && std::string(std::getenv("WINDBOB_NO_BROWSER")) == "1")
    GTEST_SKIP() << "WINDBOB_NO_BROWSER=1: scripts/setup.sh did not install chromium";
  ASSERT_EQ(std::system("command -v chromium >/dev/null 2>&1"), 0)
      << "chromium is not installed (scripts/setup.sh installs it)";
  const fs::path dir =
      fs::temp_directory_path() / ("windbob_browser_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "profile");
  const std::string store_path = (dir / "c.sqlite").string();
  testing::TestCampaign spec;
  spec.throttles_pct = {30, 50};
  testing::build_test_store(store_path, spec);
  ReportOptions options;
  options.out_dir = dir / "report";
  const store::Database db = store::Database::open_existing(store_path);
  const ReportResult r = run_report(db, options);
  ASSERT_GE(r.figures_drawn, 5);

  const std::string url = "file://" + fs::absolute(r.index_html).string();
  const std::string dom =
      run_capture(chromium_command(dir / "profile") + " --dump-dom '" + url + "' 2>/dev/null");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      dom, m, std::regex("id=\"image-check\"[^>]*data-loaded=\"(\\d+)\" data-total=\"(\\d+)\"")))
      << "the page's image check did not run; DOM starts: " << dom.substr(0, 400);
  EXPECT_EQ(std::stoi(m[1]), std::stoi(m[2])) << "some images did not load";
  EXPECT_EQ(std::stoi(m[2]), r.figures_drawn) << "one image per drawn figure";

  const fs::path shot = dir / "screenshot.png";
  run_capture(chromium_command(dir / "profile") + " --window-size=1280,3000 --screenshot='" +
              shot.string() + "' '" + url + "' 2>/dev/null");
  ASSERT_TRUE(fs::exists(shot));
  EXPECT_GT(fs::file_size(shot), 50000u);
  // Kept for a look when WINDBOB_KEEP_SCREENSHOT names a file.
  if (const char* keep = std::getenv("WINDBOB_KEEP_SCREENSHOT"))
    fs::copy_file(shot, keep, fs::copy_options::overwrite_existing);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace windbob::reports
