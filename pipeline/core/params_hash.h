#pragma once
// A stable fingerprint of a stage's parameters and inputs: FNV-1a (64 bit) over
// the canonical dump of a JSON value (nlohmann sorts object keys), as 16 hex
// digits. Not cryptographic; it only tells "same settings" from "changed".

#include <nlohmann/json.hpp>
#include <string>

namespace windbob {
std::string params_hash(const nlohmann::json& params);
}
