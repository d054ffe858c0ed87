// The manifest parser on arbitrary text, as windbob run reads a manifest file.

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "pipeline/config/manifest.h"
#include "pipeline/core/error.h"
#include "pipeline/core/json_reader.h"
#include "tests/fuzz/targets/fuzz_targets.h"

namespace windbob::fuzz {

FuzzOutcome fuzz_manifest(std::string_view text) {
  // A folder that does not exist: paths resolve against it and are never opened.
  const std::string file = "/nonexistent-fuzz/manifest.json";
  const campaign::ManifestReadOptions options{.require_files = false};
  try {
    const nlohmann::json doc = JsonReader::parse_text(std::string(text), file);
    const campaign::Manifest m = campaign::manifest_from_json(doc, file, options);
    campaign::apparatus_and_camera_from_text(std::string(text), file);
    // What write_manifest writes must read back as the same manifest.
    const nlohmann::json written = campaign::manifest_to_json(m, "/nonexistent-fuzz");
    const campaign::Manifest again = campaign::manifest_from_json(written, file, options);
    if (campaign::manifest_to_json(again, "/nonexistent-fuzz") != written)
      throw std::logic_error("manifest changed on write and read back: " + written.dump());
    return {true, ""};
  } catch (const InputError& e) {
    return {false, e.what()};
  }
}

}  // namespace windbob::fuzz
