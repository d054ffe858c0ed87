// The camera's calibration (windbob-calibrate --store): each view's RMS
// reprojection error beside the overall one, and every detected corner over the
// frame, to show how much of the image the board covered (a lens is known only
// where corners were seen; the corners of the frame matter most).

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "pipeline/store/camera.h"
#include "reports/figures.h"

namespace windbob::reports {

PageFigure camera_calibration_figure(const FigureTarget& target) {
  const ReportContext& ctx = *target.ctx;
  const auto camera = store::latest_camera_calibration(*ctx.db);
  if (!camera) return PageFigure{};  // no calibration in this store: no figure
  PageFigure fig =
      page_figure("camera_calibration",
                  "Camera calibration: reprojection error per view and the corners' coverage");
  const auto views = store::list_camera_views(*ctx.db, camera->calibration_id);
  if (views.empty()) return missing(fig, "The stored calibration has no views.");

  std::vector<double> view_index, view_rms, cx, cy, cview;
  double worst = 0;
  for (const auto& v : views) {
    view_index.push_back(v.view);
    view_rms.push_back(v.rms_px);
    worst = std::max(worst, v.rms_px);
    for (const auto& p : v.corners_px) {
      cx.push_back(p[0]);
      cy.push_back(p[1]);
      cview.push_back(v.view);
    }
  }
  // Share of a 10 × 10 grid over the frame with at least one corner in it.
  bool cell[10][10] = {};
  for (size_t i = 0; i < cx.size(); ++i) {
    const int a = std::clamp(static_cast<int>(10 * cx[i] / camera->image_width_px), 0, 9);
    const int b = std::clamp(static_cast<int>(10 * cy[i] / camera->image_height_px), 0, 9);
    cell[a][b] = true;
  }
  int covered = 0;
  for (const auto& row : cell)
    for (bool c : row) covered += c;

  FigureSpec spec;
  spec.stem = "camera_calibration";
  spec.width_px = 1400;
  spec.height_px = 600;
  spec.blocks.push_back(
      make_block("per view: RMS reprojection error", {"view", "rms_px"}, {&view_index, &view_rms}));
  spec.blocks.push_back(
      make_block("detected corners", {"x_px", "y_px", "view"}, {&cx, &cy, &cview}));
  spec.body = "set multiplot layout 1,2\n" +
              plot_preamble("RMS reprojection error per view", "view", "RMS error (px)") +
              fmt::format(
                  "set yrange [0:{:.4g}]\n"
                  "set style fill solid 0.6\nset boxwidth 0.7\n"
                  "plot DATA index 0 using 1:2 with boxes lc rgb \"{}\" title \"view\", \\\n"
                  "     {:.6g} with lines lw 2 lc rgb \"{}\" title \"all corners: {:.3f} px\"\n"
                  "set title \"detected corners over the {}×{} frame\"\n"
                  "set xlabel \"x (px)\"\nset ylabel \"y (px)\"\nunset grid\n"
                  "set xrange [0:{}]\nset yrange [{}:0]\nset size ratio -1\n"
                  "plot DATA index 1 using 1:2 with points pt 7 ps 0.35 lc rgb \"{}\" notitle\n"
                  "unset multiplot\n",
                  1.15 * std::max(worst, camera->rms_px), series_colour(0), camera->rms_px,
                  series_colour(5), camera->rms_px, camera->image_width_px, camera->image_height_px,
                  camera->image_width_px, camera->image_height_px, series_colour(1));
  std::string dist;
  for (double d : camera->distortion) dist += fmt::format("{}{:.4g}", dist.empty() ? "" : ", ", d);
  fig.caption = fmt::format(
      "windbob-calibrate on {} ({} of {} frames with the whole board, {} model): f_x {:.2f}, f_y "
      "{:.2f} px, "
      "principal point ({:.2f}, {:.2f}) px, distortion [{}], RMS reprojection error {:.3f} px over "
      "every "
      "corner. Left: each view's own RMS error (a view far above the others is usually a blurred "
      "frame or "
      "a board that is not flat). Right: every detected corner; they reach {} of 100 cells of a 10 "
      "× 10 "
      "grid over the frame. The lens is measured only where corners were seen: empty corners of "
      "the frame "
      "mean its distortion there is extrapolated.",
      camera->source, camera->n_views, camera->n_frames, camera->model, camera->fx_px,
      camera->fy_px, camera->cx_px, camera->cy_px, dist, camera->rms_px, covered);
  return draw(fig, spec, target);
}

}  // namespace windbob::reports
