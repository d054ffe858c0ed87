// Fig. 10 of the paper: the tracked ball centre in pixels over time, one run.

#include <cmath>

#include <fmt/format.h>

#include "reports/figures.h"

namespace windbob::reports {

PageFigure fig10_pixel_track(const FigureTarget& target) {
  const ReportContext& ctx = *target.ctx;
  PageFigure fig = page_figure("fig10", "Fig. 10 — Tracked ball centre in the image");
  if (!ctx.featured_run_id) return missing(fig, "No run with tracked frames in this store yet.");
  const std::string& run_id = *ctx.featured_run_id;
  const store::PixelTrack track = store::read_pixel_track(*ctx.db, run_id);
  if (track.size() == 0)
    return missing(fig, "Run " + run_id + " has no detections yet (windbob-track has not run).");

  std::size_t found = 0;
  for (double x : track.cx_px) found += std::isfinite(x) ? 1 : 0;
  const auto ref = store::read_image_reference(*ctx.db, run_id);
  const store::RunRecord* run = ctx.run(run_id);
  std::string throttle;
  if (run && run->throttle_pct) throttle = fmt::format(" (throttle {:.0f} %)", *run->throttle_pct);
  fig.caption = fmt::format(
      "Run {}{}: ball centre found by the tracker in {} of {} frames (gaps are frames "
      "without a credible ball, never filled in). Image x grows to the right, y "
      "downwards (the lower panel's axis is flipped so the plot moves as the ball "
      "does).{}",
      run_id, throttle, found, track.size(),
      ref ? " Dashed: the rest position found from the still start." : "");

  FigureSpec spec;
  spec.stem = "fig10_pixel_track";
  spec.blocks.push_back(make_block("detections of run " + run_id,
                                   {"t_s", "cx_px", "cy_px", "radius_px"},
                                   {&track.t_s, &track.cx_px, &track.cy_px, &track.radius_px}));
  std::string rest_x, rest_y;
  if (ref) {
    rest_x =
        fmt::format(", \\\n     {:.3f} with lines dt 2 lc rgb \"black\" title \"rest position\"",
                    ref->rest_x_px);
    rest_y =
        fmt::format(", \\\n     {:.3f} with lines dt 2 lc rgb \"black\" title \"rest position\"",
                    ref->rest_y_px);
  }
  spec.body =
      "set multiplot layout 2,1 margins 0.1,0.97,0.09,0.93 spacing 0,0.06\n"
      "set title " +
      gnuplot_string("Tracked ball centre, run " + run_id) +
      "\n"
      "set grid\nset key top right box opaque\n"
      "set ylabel \"horizontal position x (px)\"\n"
      "plot DATA index 0 using 1:2 with lines lw 1.5 lc rgb \"" +
      std::string(series_colour(0)) + "\" title \"ball centre x\"" + rest_x +
      "\n"
      "unset title\nset xlabel \"time t (s)\"\n"
      "set ylabel \"vertical position y (px, image y down)\"\n"
      "set yrange [*:*] reverse\n"
      "plot DATA index 0 using 1:3 with lines lw 1.5 lc rgb \"" +
      std::string(series_colour(3)) + "\" title \"ball centre y\"" + rest_y +
      "\n"
      "unset multiplot\n";
  return draw(fig, spec, target);
}

}  // namespace windbob::reports
