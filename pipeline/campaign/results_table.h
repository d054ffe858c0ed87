#pragma once
// What `windbob run` prints at the end, for the user to set beside the
// anemometer: the per-throttle wind table (every method's mean ± std over the
// last window of each wind run, the anemometer's beside it, the calibration
// lines) and where the report is. Read back from the store, so it shows what
// was stored, fresh or not.

#include <string>
#include <vector>

namespace windbob::campaign {

// Empty when the store holds no summaries yet (e.g. `--until kinematics`).
std::string results_table(const std::string& store_path);

// A number of the table marked suspect (summary/quality.h): a line naming the
// run, the method, the model when not the base one, and the reasons; and
// whether it rests on damaged video frames.
struct SuspectNumber {
  std::string line;
  bool damaged_frames = false;
};
// Empty when every number rests on sound data.
std::vector<SuspectNumber> suspect_numbers(const std::string& store_path);

}  // namespace windbob::campaign
