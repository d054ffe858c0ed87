#include "pipeline/init/init_campaign.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>

#include <fmt/format.h>

#include "pipeline/anemometer/anemometer_log.h"
#include "pipeline/config/manifest.h"
#include "pipeline/core/error.h"

namespace windbob::init {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool is_video(const fs::path& p) {
  static const std::set<std::string> ext = {".mp4", ".mov", ".mkv", ".webm", ".avi", ".m4v"};
  return ext.count(lower(p.extension().string())) > 0;
}

bool is_log_candidate(const fs::path& p) {
  const std::string e = lower(p.extension().string());
  return e == ".csv" || e == ".txt" || e == ".log";
}

std::string run_id_of(const fs::path& p, std::set<std::string>& used) {
  std::string id;
  for (char c : p.stem().string())
    id += std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' ? c : '_';
  if (id.empty()) id = "run";
  std::string unique = id;
  for (int k = 2; used.count(unique); ++k) unique = id + "_" + std::to_string(k);
  used.insert(unique);
  return unique;
}

// A throttle suggested by the name ("t30", "throttle_45"): the last number in it.
std::optional<int> number_in_name(const std::string& stem) {
  std::optional<int> found;
  for (size_t i = 0; i < stem.size();) {
    if (!std::isdigit(static_cast<unsigned char>(stem[i]))) {
      ++i;
      continue;
    }
    size_t j = i;
    while (j < stem.size() && std::isdigit(static_cast<unsigned char>(stem[j]))) ++j;
    if (j - i <= 3) found = std::stoi(stem.substr(i, j - i));
    i = j;
  }
  if (found && *found > 100) return std::nullopt;
  return found;
}

// Whether the file is an anemometer log, and whether its times are clock times
// (then the run needs video_start_clock).
struct LogKind {
  bool log = false;
  bool clock = false;
};
LogKind log_kind(const fs::path& p) {
  try {
    anemometer::read_anemometer_log(p.string(), std::nullopt);
    return {true, false};
  } catch (const std::exception&) {
  }
  try {
    anemometer::read_anemometer_log(p.string(), std::string("2000-01-01T00:00:00"));
    return {true, true};
  } catch (const std::exception&) {
  }
  return {};
}

std::string describe(const VideoSurvey& v) {
  std::string s = fmt::format("{}x{} at {:.3f} fps, {:.2f} s ({} frames), {}", v.info.width,
                              v.info.height, v.info.fps, v.info.duration_s,
                              static_cast<long long>(v.info.n_frames), v.info.codec);
  if (v.first_motion_frame) {
    s += fmt::format("; first motion at frame {} ({:.2f} s)",
                     static_cast<long long>(*v.first_motion_frame), v.first_motion_s.value_or(0));
  } else {
    s += "; no motion in the frames scanned";
  }
  return s + fmt::format("; {:.2f} % of the picture moves per frame", 100 * v.motion_fraction);
}

}  // namespace

InitResult init_campaign(const std::string& folder, const InitOptions& options) {
  const fs::path dir(folder);
  if (!fs::is_directory(dir)) throw InputError(folder, "", "not a folder");
  InitResult out;
  out.manifest_path = options.out.empty() ? (dir / "manifest.json").string() : options.out;
  if (fs::exists(out.manifest_path) && !options.force)
    throw InputError(out.manifest_path, "",
                     "already exists; windbob init does not overwrite a manifest (--force does)");

  std::vector<fs::path> videos, logs;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    if (is_video(e.path()))
      videos.push_back(e.path());
    else if (is_log_candidate(e.path()))
      logs.push_back(e.path());
  }
  std::sort(videos.begin(), videos.end());
  std::sort(logs.begin(), logs.end());
  if (videos.empty())
    throw InputError(folder, "", "no video (.mp4, .mov, .mkv, .webm, .avi, .m4v) in the folder");
  for (const auto& v : videos) out.videos.push_back(survey_video(v.string(), options.survey));

  // The free swing: by name, else the video whose picture moves most.
  size_t free_index = 0;
  std::string free_reason;
  for (size_t i = 0; i < videos.size() && free_reason.empty(); ++i) {
    const std::string n = lower(videos[i].stem().string());
    if (n.find("free") != std::string::npos || n.find("swing") != std::string::npos) {
      free_index = i;
      free_reason = "its name says so";
    }
  }
  if (free_reason.empty()) {
    for (size_t i = 1; i < videos.size(); ++i)
      if (out.videos[i].motion_fraction > out.videos[free_index].motion_fraction) free_index = i;
    free_reason = "guessed: the video that moves most (a large oscillation)";
  }

  std::set<std::string> used_ids, used_logs;
  json runs = json::array();
  const std::string todo_mark = "TODO: ";
  for (size_t i = 0; i < videos.size(); ++i) {
    const VideoSurvey& v = out.videos[i];
    const bool is_free = i == free_index;
    json run = {{"id", run_id_of(videos[i], used_ids)},
                {"kind", is_free ? "free_swing" : "wind"},
                {"video", videos[i].filename().string()}};
    std::vector<std::string> notes = {describe(v)};
    if (is_free) notes.push_back("free swing: " + free_reason);
    if (!is_free) {
      const std::string stem = lower(videos[i].stem().string());
      for (const auto& l : logs) {
        const std::string ls = lower(l.stem().string());
        if (used_logs.count(l.string()) || ls.rfind(stem, 0) != 0) continue;
        const LogKind k = log_kind(l);
        if (!k.log) continue;
        used_logs.insert(l.string());
        run["anemometer_log"] = l.filename().string();
        if (k.clock) {
          const std::string t = run["id"].get<std::string>() +
                                ".video_start_clock: the log has clock times; give the clock "
                                "time of the video's first frame (YYYY-MM-DDTHH:MM:SS.fff)";
          notes.push_back(todo_mark + "add video_start_clock: the log has clock times");
          out.todo.push_back(t);
        }
        break;
      }
      const auto suggested = number_in_name(videos[i].stem().string());
      notes.push_back(todo_mark + "add throttle_pct (the blower's throttle, %)" +
                      (suggested ? "; the name suggests " + std::to_string(*suggested) : ""));
      out.todo.push_back(run["id"].get<std::string>() + ".throttle_pct: the blower's throttle");
    }
    run["_comment"] = notes;
    runs.push_back(std::move(run));
  }
  for (const auto& l : logs)
    if (!used_logs.count(l.string()) && log_kind(l).log)
      out.todo.push_back(l.filename().string() +
                         ": an anemometer log named after no video; give it to its run as "
                         "anemometer_log");

  const campaign::Apparatus defaults;
  out.todo.insert(out.todo.begin(),
                  {"apparatus.string_length_m: measure the string from the pivot to the ball's "
                   "surface (the value written is a placeholder)",
                   "apparatus.ball_mass_kg and apparatus.ball_diameter_m: weigh and measure the "
                   "ball (the values written are a 40 mm ping-pong ball's); the diameter also "
                   "sets the image scale that places the pivot"});
  fs::path abs = fs::absolute(dir).lexically_normal();
  if (abs.filename().empty()) abs = abs.parent_path();  // "folder/" and "."
  std::string name = abs.filename().string();
  if (name.empty()) name = "campaign";
  json doc = {{"_comment",
               json::array(
                   {"Written by windbob init from the files in this folder: check every value "
                    "and fill in each TODO (see docs/manifest.md).",
                    "TODO: " + out.todo[0], "TODO: " + out.todo[1]})},
              {"campaign", name},
              {"apparatus",
               {{"_comment", "TODO: placeholders; measure the string, weigh and measure the ball"},
                {"string_length_m", defaults.string_length_m},
                {"ball_mass_kg", defaults.ball_mass_kg},
                {"ball_diameter_m", defaults.ball_diameter_m}}},
              {"runs", runs}};
  for (size_t k = 2; k < out.todo.size(); ++k) doc["_comment"].push_back("TODO: " + out.todo[k]);

  // The reader validates what was written, with the files checked.
  campaign::manifest_from_json(doc, out.manifest_path, {.require_files = true});
  const std::string tmp = out.manifest_path + ".tmp";
  {
    std::ofstream f(tmp);
    if (!f) throw InputError(out.manifest_path, "", "cannot open for writing");
    f << doc.dump(2) << '\n';
    if (!f.flush()) throw InputError(out.manifest_path, "", "write failed");
  }
  std::error_code ec;
  fs::rename(tmp, out.manifest_path, ec);
  if (ec)
    throw InputError(out.manifest_path, "",
                     "cannot move the finished file into place: " + ec.message());
  out.manifest = std::move(doc);
  return out;
}

}  // namespace windbob::init
