#include "reports/summary_window_marks.h"

#include <fmt/format.h>

#include "pipeline/estimate/settled_window.h"
#include "pipeline/store/estimates.h"

namespace windbob::reports {

SummarySpan summary_span(const store::Database& db, const std::string& run_id) {
  SummarySpan span;
  for (const store::SummaryRecord& s : store::list_summaries(db))
    if (s.run_id == run_id) {
      span.found = true;
      span.begin_s = s.t_begin_s;
      span.end_s = s.t_end_s;
      span.settle_s = s.settle_s;
      span.coverage = s.coverage;
      span.window_short = s.window_short;
      break;
    }
  return span;
}

std::string shade_window(const SummarySpan& span) {
  if (!span.found) return {};
  return fmt::format(
      "set object 1 rect from {:.6g}, graph 0 to {:.6g}, graph 1 behind "
      "fc rgb \"#e4ecf7\" fs solid 1.0 noborder\n"
      "set label 1 \"summary window{}\" at {:.6g}, graph 0.97 offset 0.5,0 "
      "tc rgb \"#3a5a85\" front\n",
      span.begin_s, span.end_s, span.window_short ? " (short)" : "", span.begin_s);
}

std::string span_caption(const SummarySpan& span, double window_s) {
  if (!span.found)
    return fmt::format("the dotted line marks the start of the last {:.0f} s (no summary yet).",
                       window_s);
  std::string settled = span.settle_s ? "" : " (no settling found in θ)";
  if (span.settle_s) settled = fmt::format(" (θ settled at {:.2f} s)", *span.settle_s);
  std::string coverage = "no frames";
  if (span.coverage)
    coverage = fmt::format("{:.0f} % of its frames with an angle", 100 * *span.coverage);
  std::string marks;
  if (span.window_short)
    marks += fmt::format("; short: less than {:.0f} s after settling", window_s);
  if (!span.coverage || *span.coverage < estimate::kLowCoverage) marks += "; low coverage";
  return fmt::format("the shaded span {:.2f}–{:.2f} s is the summary window{}, {}{}.", span.begin_s,
                     span.end_s, settled, coverage, marks);
}

}  // namespace windbob::reports
