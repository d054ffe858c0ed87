// Fig. 9 of the paper: the free swing (released from rest near 84°, blower off)
// and the fitted model, with the residual below.

#include "reports/figures.h"

namespace windbob::reports {

PageFigure fig09_free_swing_fit(const FigureTarget& target) {
  const ReportContext& ctx = *target.ctx;
  PageFigure fig;
  fig.id = "fig09";
  fig.title = "Fig. 9 — Free-swing model fit";
  if (!ctx.free_swing_run_id)
    return missing(fig, "The campaign has no free-swing run, so there is no model fit to show.");
  if (!store::has_table(*ctx.db, "fit"))
    return missing(fig, "This store has no fit table yet (windbob-fit has not run).");
  return missing(fig, "No fit of the free swing is in the store yet (windbob-fit has not run).");
}

}  // namespace windbob::reports
