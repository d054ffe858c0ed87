#pragma once
// The whole report of a campaign , drawn from the store and the model
// only: figures (PNG, SVG, data file and gnuplot script each), CSV exports of
// every store table, and an index.html that shows them. The last step of
// `windbob run`, and what `windbob-report` runs.

#include <filesystem>
#include <string>
#include <vector>

#include "pipeline/core/stage_contract.h"
#include "pipeline/store/database.h"
#include "reports/report_context.h"

namespace windbob::reports {

// message: the figures and tables drawn, and where index.html is.
struct ReportResult : StageResult {
  std::filesystem::path dir;         // the finished report folder
  std::filesystem::path index_html;  // dir / "index.html"
  int figures_drawn = 0;
  int figures_missing = 0;         // replaced by a note: their data is not in the store
  int figures_failed = 0;          // gnuplot failed: the note says why
  std::vector<std::string> notes;  // "fig09: …" for each figure not drawn
  std::size_t tables_exported = 0;
  double elapsed_s = 0;
};

// Builds the report in a temporary folder beside the target and moves it into
// place in one step, so a failed report never replaces a good one or leaves half
// of one. Throws on what stops the whole report (unreadable store, unwritable
// folder); a figure that cannot be drawn is a note on the page instead.
ReportResult run_report(const store::Database& db, const ReportOptions& options);

}  // namespace windbob::reports
