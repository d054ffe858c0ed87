#pragma once
// The summary window drawn on a run's time plots (Figs. 11 and 13): the span
// the per-throttle numbers average over, as stored by windbob-summarize, shaded,
// with the time the wind settled and the window's coverage in the caption.

#include <optional>
#include <string>

#include "pipeline/store/database.h"

namespace windbob::reports {

struct SummarySpan {
  bool found = false;  // a base-model summary of the run exists
  double begin_s = 0, end_s = 0;
  std::optional<double> settle_s, coverage;
  bool window_short = false;
};

// The run's base-model summary window (every method shares it).
SummarySpan summary_span(const store::Database& db, const std::string& run_id);

// gnuplot commands that shade the span behind the next plots (all panels of a
// multiplot) and label it; empty without a span.
std::string shade_window(const SummarySpan& span);

// A sentence for the caption: where the window lies and why, its coverage and
// its marks; without a span, the last `window_s` seconds as a dotted line.
std::string span_caption(const SummarySpan& span, double window_s);

}  // namespace windbob::reports
