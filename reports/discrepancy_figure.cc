// The discrepancy workflow's before/after figure (DESIGN §5). The figure itself
// is drawn by that workflow's issue; until then the page shows its table.

#include "pipeline/store/report_queries.h"
#include "reports/csv_export.h"
#include "reports/figures.h"

namespace windbob::reports {

PageFigure discrepancy_figure(const FigureTarget& target) {
  const ReportContext& ctx = *target.ctx;
  PageFigure fig;
  fig.id = "discrepancy";
  fig.title = "Model discrepancy — before and after the identified effects";
  if (!store::has_table(*ctx.db, "discrepancy"))
    return missing(fig, "This store has no discrepancy table yet (windbob-diagnose has not run).");
  const store::TableDump dump = store::dump_table(*ctx.db, "discrepancy");
  if (dump.rows.empty())
    return missing(fig, "The discrepancy table is empty (windbob-diagnose has not run).");
  HtmlTable t;
  t.caption = "Discrepancy workflow results (table discrepancy)";
  t.header = dump.columns;
  for (const auto& row : dump.rows) {
    std::vector<std::string> cells;
    for (const auto& c : row) cells.push_back(display_text(c));
    t.rows.push_back(std::move(cells));
  }
  fig.tables.push_back(std::move(t));
  return missing(fig, "The before/after figure is drawn by the discrepancy workflow; its results "
                      "are tabulated below.");
}

}  // namespace windbob::reports
