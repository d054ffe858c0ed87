#pragma once
// The report's figures, one function per figure (one file each, figNN_*.cc).
// Each draws from the store and the model only and returns the page entry: the
// drawn files, or a note saying what data is missing.

#include <filesystem>
#include <optional>
#include <string>

#include "pipeline/store/report_queries.h"
#include "reports/gnuplot_figure.h"
#include "reports/html_page.h"
#include "reports/report_context.h"

namespace windbob::reports {

// Where figures are drawn: `dir` on disk, `href_dir` as index.html links it.
struct FigureTarget {
  const ReportContext* ctx = nullptr;
  std::filesystem::path dir;
  std::string href_dir = "figures";
};

// A page entry with its anchor and title, for draw() or missing() to complete.
PageFigure page_figure(std::string id, std::string title);
// Renders `spec` and fills the figure's file links; a gnuplot failure becomes a
// failed note (the report still completes, and says so).
PageFigure draw(PageFigure figure, const FigureSpec& spec, const FigureTarget& target);
// The figure replaced by a note.
PageFigure missing(PageFigure figure, std::string note);

// Colours of the Okabe–Ito palette, readable by colour-blind readers and in print.
const char* series_colour(std::size_t i);

// One number as fmt's `format` (e.g. "{:.4f}") writes it.
std::string format_number(const char* format, double v);

// The head most single-plot scripts share: the title and the axes' labels (as
// gnuplot strings), a grid, and where the key goes (e.g. "top left box
// opaque"; empty: gnuplot's default).
std::string plot_preamble(const std::string& title, const std::string& xlabel,
                          const std::string& ylabel, const std::string& key = "");

// The wind estimators the figures draw, named and coloured alike in every
// figure, in drawing order: the noisy per-sample methods first, the filters on top.
struct EstimatorLook {
  const char* method;  // as the estimate table stores it
  const char* label;
  std::size_t colour;  // series_colour index
};
inline constexpr EstimatorLook kEstimatorLooks[] = {
    {"equilibrium", "equilibrium", 1},
    {"dynamic", "dynamic", 0},
    {"ekf", "EKF", 2},
    {"ekf_smoothed", "EKF + RTS smoother", 3},
};

// The wind a run's simulated overlay uses: the anemometer when the store has a
// reading, else the equilibrium estimate from the run's last-window mean angle.
struct RunWind {
  double wind_m_s = 0;
  std::string source;  // e.g. "anemometer 4.15 m/s"
};
// The anemometer's wind for a run: the manifest's single reading, else the
// summary's mean over the last window, else the mean of its whole log.
struct AnemometerWind {
  double mean_m_s = 0;
  double std_m_s = 0;  // 0 for a single reading
  std::string source;  // e.g. "anemometer log, last 10 s"
};
std::optional<AnemometerWind> anemometer_wind(const ReportContext& ctx,
                                              const store::RunRecord& run);

RunWind overlay_wind(const ReportContext& ctx, const store::RunRecord& run,
                     const store::AngleTrack& track);

PageFigure fig07_simulated_estimators(const FigureTarget& target);
PageFigure fig09_free_swing_fit(const FigureTarget& target);
PageFigure fig10_pixel_track(const FigureTarget& target);
PageFigure fig11_angles(const FigureTarget& target);
PageFigure fig12a_throttle_histories(const FigureTarget& target);
PageFigure fig12b_equilibrium_angle(const FigureTarget& target);
PageFigure fig13_run_estimators(const FigureTarget& target);
PageFigure fig14_estimates_vs_anemometer(const FigureTarget& target);
// Only when the store holds estimates with a diagnosed model (windbob run --diagnose).
std::optional<PageFigure> fig14_diagnosed(const FigureTarget& target);
// The gap estimate − anemometer per throttle, with the base model and (when
// there is one) the diagnosed model.
PageFigure anemometer_gap_figure(const FigureTarget& target);
PageFigure discrepancy_figure(const FigureTarget& target);
// Only when a run has 3-D estimates: each run's top view with the wind's arrow.
std::optional<PageFigure> wind_direction_figure(const FigureTarget& target);
// Only when the store holds a camera calibration (windbob-calibrate --store).
PageFigure camera_calibration_figure(const FigureTarget& target);

}  // namespace windbob::reports
