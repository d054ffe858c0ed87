// The synthetic campaign spec reader on arbitrary text, as windbob-synth reads
// a spec file.

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "datasets/campaign_spec.h"
#include "pipeline/core/error.h"
#include "pipeline/core/json_reader.h"
#include "tests/fuzz/targets/fuzz_targets.h"

namespace windbob::fuzz {

FuzzOutcome fuzz_campaign_spec(std::string_view text) {
  const std::string file = "fuzz-spec.json";
  try {
    const nlohmann::json doc = JsonReader::parse_text(std::string(text), file);
    const synth::CampaignSpec spec = synth::spec_from_json(JsonReader(doc, file));
    synth::validate(spec);
    // The spec written into truth.json must read back as the same spec.
    const nlohmann::json written = synth::spec_to_json(spec);
    const nlohmann::json again =
        synth::spec_to_json(synth::spec_from_json(JsonReader(written, file)));
    if (again != written)
      throw std::logic_error("spec changed on write and read back: " + written.dump());
    return {true, ""};
  } catch (const InputError& e) {
    return {false, e.what()};
  } catch (const std::invalid_argument& e) {
    // validate()'s own error; windbob-synth prints it after the file name.
    return {false, file + ": " + e.what()};
  }
}

}  // namespace windbob::fuzz
