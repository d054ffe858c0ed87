#include <cmath>

#include <fmt/format.h>

#include "pipeline/store/estimates.h"

#include "pipeline/model/derived.h"
#include "reports/figures.h"
#include "reports/run_simulation.h"

namespace windbob::reports {

PageFigure page_figure(std::string id, std::string title) {
  PageFigure figure;
  figure.id = std::move(id);
  figure.title = std::move(title);
  return figure;
}

PageFigure draw(PageFigure figure, const FigureSpec& spec, const FigureTarget& target) {
  try {
    const FigureFiles files = render_figure(spec, target.dir, target.ctx->options.gnuplot);
    const auto href = [&](const std::filesystem::path& p) {
      return target.href_dir + "/" + p.filename().string();
    };
    figure.png = href(files.png);
    figure.svg = href(files.svg);
    figure.data = href(files.data);
    figure.script = href(files.script);
  } catch (const FigureError& e) {
    figure.note = std::string("This figure could not be drawn: ") + e.what();
    figure.failed = true;
  }
  return figure;
}

PageFigure missing(PageFigure figure, std::string note) {
  figure.note = std::move(note);
  return figure;
}

const char* series_colour(std::size_t i) {
  static const char* const kColours[] = {"#0072B2", "#E69F00", "#009E73", "#D55E00",
                                         "#CC79A7", "#56B4E9", "#000000", "#999999"};
  return kColours[i % (sizeof kColours / sizeof kColours[0])];
}

std::string format_number(const char* format, double v) {
  return fmt::format(fmt::runtime(format), v);
}

std::string plot_preamble(const std::string& title, const std::string& xlabel,
                          const std::string& ylabel, const std::string& key) {
  std::string s = "set title " + gnuplot_string(title) + "\nset xlabel " + gnuplot_string(xlabel) +
                  "\nset ylabel " + gnuplot_string(ylabel) + "\nset grid\n";
  if (!key.empty()) s += "set key " + key + "\n";
  return s;
}

std::optional<AnemometerWind> anemometer_wind(const ReportContext& ctx,
                                              const store::RunRecord& run) {
  if (run.anemometer_m_s) return AnemometerWind{*run.anemometer_m_s, 0, "anemometer reading"};
  for (const auto& s : store::list_summaries(*ctx.db))
    if (s.run_id == run.run_id && s.anemometer_mean_m_s) {
      return AnemometerWind{*s.anemometer_mean_m_s, s.anemometer_std_m_s.value_or(0),
                            fmt::format("anemometer log, last {:.0f} s", s.window_s)};
    }
  const auto readings = store::get_anemometer(*ctx.db, run.run_id);
  if (readings.empty()) return std::nullopt;
  double sum = 0, sum2 = 0;
  for (const auto& r : readings) sum += r.speed_m_s;
  const double mean = sum / readings.size();
  for (const auto& r : readings) sum2 += (r.speed_m_s - mean) * (r.speed_m_s - mean);
  return AnemometerWind{mean, readings.size() > 1 ? std::sqrt(sum2 / (readings.size() - 1)) : 0,
                        "anemometer log, whole run"};
}

RunWind overlay_wind(const ReportContext& ctx, const store::RunRecord& run,
                     const store::AngleTrack& track) {
  if (const auto a = anemometer_wind(ctx, run)) {
    return {a->mean_m_s, fmt::format("{:.2f} m/s ({})", a->mean_m_s, a->source)};
  }
  const WindowStats late = last_window_theta(track, ctx.options.summary_window_s);
  const double w = late.n ? model::wind_from_equilibrium_m_s(ctx.params, late.mean) : 0.0;
  return {w, fmt::format("{:.2f} m/s from the equilibrium angle of the last {:.0f} s", w,
                         ctx.options.summary_window_s)};
}

}  // namespace windbob::reports
