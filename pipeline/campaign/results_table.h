#pragma once
// What `windbob run` prints at the end, for the user to set beside the
// anemometer: the per-throttle wind table (every method's mean ± std over the
// last window of each wind run, the anemometer's beside it, the calibration
// lines) and where the report is. Read back from the store, so it shows what
// was stored, fresh or not.

#include <string>

namespace windbob::campaign {

// Empty when the store holds no summaries yet (e.g. `--until kinematics`).
std::string results_table(const std::string& store_path);

}  // namespace windbob::campaign
