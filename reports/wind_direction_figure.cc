// The wind's direction seen from above: per wind run with 3-D estimates, the
// ball's path in the horizontal plane (x: the camera's downwind, y: away from
// the camera) over the summary window, and an arrow along the EKF 3-D's mean
// direction, its length the mean speed over the scale the caption gives. Only
// when some run has 3-D estimates (camera intrinsics in the manifest).

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "pipeline/store/estimates.h"
#include "pipeline/store/kinematics.h"
#include "reports/figures.h"

namespace windbob::reports {

namespace {
constexpr double kArrowMPerMS = 0.02;  // arrow length per wind speed (m per m/s)
}  // namespace

std::optional<PageFigure> wind_direction_figure(const FigureTarget& target) {
  const ReportContext& ctx = *target.ctx;
  const auto summaries = store::list_summaries(*ctx.db);
  std::vector<const store::SummaryRecord*> with_dir;
  for (const auto& s : summaries)
    if (s.method == "ekf_3d" && s.dir_mean_deg && s.mean_m_s) with_dir.push_back(&s);
  if (with_dir.empty()) return std::nullopt;

  PageFigure fig = page_figure("wind_direction", "The wind's direction from above (3-D estimates)");
  FigureSpec spec;
  spec.stem = "wind_direction";
  const int cols = std::min<int>(3, static_cast<int>(with_dir.size()));
  const int rows = (static_cast<int>(with_dir.size()) + cols - 1) / cols;
  spec.width_px = 450 * cols;
  spec.height_px = 420 * rows;
  std::string body =
      fmt::format("set multiplot layout {},{}\nset size ratio -1\nset grid\n", rows, cols);
  std::string caption_runs;
  for (const store::SummaryRecord* s : with_dir) {
    std::vector<double> x, y;
    for (const auto& k : store::get_kinematics(*ctx.db, s->run_id))
      if (k.t_s >= s->t_begin_s && k.t_s <= s->t_end_s && k.x_m && k.y_m) {
        x.push_back(*k.x_m);
        y.push_back(*k.y_m);
      }
    const std::size_t index = spec.blocks.size();
    spec.blocks.push_back(
        make_block("ball path over the window, run " + s->run_id, {"x_m", "y_m"}, {&x, &y}));
    const double psi = *s->dir_mean_deg * std::numbers::pi / 180;
    const double len = kArrowMPerMS * *s->mean_m_s;
    const std::string title = fmt::format("run {}: {:.2f} m/s towards {:.1f}°", s->run_id,
                                          *s->mean_m_s, *s->dir_mean_deg);
    body += fmt::format(
        "unset arrow\nset arrow 1 from 0,0 to {:.6g},{:.6g} head filled lw 2.5 lc rgb \"{}\"\n"
        "set title {}\nset xlabel \"x, downwind in the image (m)\"\nset ylabel \"y, away from "
        "the camera (m)\"\nset xrange [-0.05:0.6]\nset yrange [-0.3:0.3]\n"
        "plot DATA index {} using 1:2 with points pt 7 ps 0.3 lc rgb \"{}\" title \"ball\", "
        "\\\n     0/0 with lines lw 2.5 lc rgb \"{}\" title \"wind (EKF 3-D)\"\n",
        len * std::cos(psi), len * std::sin(psi), series_colour(2), gnuplot_string(title), index,
        series_colour(0), series_colour(2));
    caption_runs += fmt::format("{}{} {:.2f} m/s at {:.1f}°", caption_runs.empty() ? "" : ", ",
                                s->run_id, *s->mean_m_s, *s->dir_mean_deg);
  }
  body += "unset multiplot\n";
  spec.body = body;
  fig.caption =
      fmt::format(
          "Top view (pivot at the origin) of the ball's centre over each run's summary "
          "window, and the EKF 3-D's mean wind over it as an arrow ({:.0f} mm per m/s); the "
          "direction is measured from x, the camera's downwind side, towards y, away from "
          "the camera: ",
          1000 * kArrowMPerMS) +
      caption_runs + ".";
  return draw(fig, spec, target);
}

}  // namespace windbob::reports
