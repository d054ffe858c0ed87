#include "pipeline/core/json_reader.h"

#include <fstream>
#include <sstream>

namespace windbob {

nlohmann::json JsonReader::parse_file(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file, "", "cannot open file");
  std::stringstream buf;
  buf << in.rdbuf();
  return parse_text(buf.str(), file);
}

nlohmann::json JsonReader::parse_text(const std::string& text, const std::string& file) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    // parse_error for the syntax, out_of_range for a number too large.
    throw InputError(file, "", std::string("not valid JSON (") + e.what() + ")");
  }
}

void JsonReader::fail(const std::string& key, const std::string& problem) const {
  throw InputError(file_, key.empty() ? (path_.empty() ? "/" : path_) : key_path(key), problem);
}

void JsonReader::require_object() const {
  if (!node_->is_object()) fail("", "expected an object, got " + node_->dump());
}

JsonReader JsonReader::child(const std::string& key) const {
  require_object();
  if (!node_->contains(key)) fail(key, "missing (expected an object)");
  const auto& c = (*node_)[key];
  if (!c.is_object() && !c.is_array()) fail(key, "expected an object or array, got " + c.dump());
  return JsonReader(c, file_, key_path(key));
}

JsonReader JsonReader::element(size_t index) const {
  if (!node_->is_array() || index >= node_->size()) fail("", "no element " + std::to_string(index));
  return JsonReader((*node_)[index], file_, path_ + "/" + std::to_string(index));
}

size_t JsonReader::array_size() const {
  if (!node_->is_array()) fail("", "expected an array, got " + node_->dump());
  return node_->size();
}

double JsonReader::number(const std::string& key) const {
  require_object();
  if (!node_->contains(key)) fail(key, "missing (expected a number)");
  const auto& v = (*node_)[key];
  if (!v.is_number()) fail(key, "expected a number, got " + v.dump());
  return v.get<double>();
}

double JsonReader::number_or(const std::string& key, double fallback) const {
  return has(key) ? number(key) : fallback;
}

double JsonReader::positive_or(const std::string& key, double fallback) const {
  const double v = number_or(key, fallback);
  if (!(v > 0)) fail(key, "expected a number > 0, got " + std::to_string(v));
  return v;
}

std::string JsonReader::string(const std::string& key) const {
  require_object();
  if (!node_->contains(key)) fail(key, "missing (expected a string)");
  const auto& v = (*node_)[key];
  if (!v.is_string()) fail(key, "expected a string, got " + v.dump());
  return v.get<std::string>();
}

std::string JsonReader::string_or(const std::string& key, const std::string& fallback) const {
  return has(key) ? string(key) : fallback;
}

bool JsonReader::boolean_or(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  const auto& v = (*node_)[key];
  if (!v.is_boolean()) fail(key, "expected true or false, got " + v.dump());
  return v.get<bool>();
}

}  // namespace windbob
