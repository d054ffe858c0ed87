#pragma once
// windbob init: a starting manifest (docs/manifest.md) from a folder of videos
// and anemometer logs, with what the files tell — each video's size, frame
// rate, duration and first frame with motion (video_survey.h), which video is
// the free swing (a name with "free" or "swing", else the one that moves most),
// which log belongs to which wind run (a log named after the video) — and, for
// what only the user knows (string length, ball mass and diameter, throttle per
// run, a clock log's start time), a placeholder and a "_comment" saying so.
// The document is checked by the manifest reader before it is written.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pipeline/init/video_survey.h"

namespace windbob::init {

struct InitOptions {
  std::string out;     // the manifest to write; empty: FOLDER/manifest.json
  bool force = false;  // overwrite an existing manifest
  SurveyOptions survey;
};

struct InitResult {
  std::string manifest_path;
  nlohmann::json manifest;
  std::vector<VideoSurvey> videos;
  std::vector<std::string> todo;  // what the user must still fill in
};

// Throws windbob::InputError naming the folder or file: no such folder, no
// video in it, an existing manifest without force, an unreadable video.
InitResult init_campaign(const std::string& folder, const InitOptions& options = {});

}  // namespace windbob::init
