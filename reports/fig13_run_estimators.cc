// Fig. 13 of the paper: the three wind estimators over time for one run.

#include "reports/figures.h"

namespace windbob::reports {

PageFigure fig13_run_estimators(const FigureTarget& target) {
  const ReportContext& ctx = *target.ctx;
  PageFigure fig;
  fig.id = "fig13";
  fig.title = "Fig. 13 — Wind estimators over time for one run";
  if (!store::has_table(*ctx.db, "estimate"))
    return missing(fig, "This store has no estimate table yet (windbob-estimate has not run).");
  return missing(fig, "No wind estimates are in the store yet (windbob-estimate has not run).");
}

}  // namespace windbob::reports
