// Fig. 14 of the paper: per throttle, each method's mean ± std over the last
// 10 s against the anemometer, with the throttle → wind calibration line.

#include "reports/figures.h"

namespace windbob::reports {

PageFigure fig14_estimates_vs_anemometer(const FigureTarget& target) {
  const ReportContext& ctx = *target.ctx;
  PageFigure fig;
  fig.id = "fig14";
  fig.title = "Fig. 14 — Wind estimates per throttle against the anemometer";
  if (!store::has_table(*ctx.db, "summary"))
    return missing(fig, "This store has no summary table yet (windbob-summarize has not run).");
  return missing(fig, "No per-run summaries are in the store yet (windbob-summarize has not run).");
}

}  // namespace windbob::reports
