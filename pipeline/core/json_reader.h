#pragma once
// Typed, path-tracking reads from a JSON document, so every error says which
// file, which key and what was expected (e.g. "m.json: /apparatus/ball_mass_kg:
// expected a number > 0, got \"heavy\"").

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "pipeline/core/error.h"

namespace windbob {

class JsonReader {
 public:
  JsonReader(const nlohmann::json& node, std::string file, std::string path = "")
      : node_(&node), file_(std::move(file)), path_(std::move(path)) {}

  // Parses a whole file; a missing file or bad syntax is an InputError.
  static nlohmann::json parse_file(const std::string& file);
  // Parses text read from `file`; bad syntax, or a number beyond a double's
  // range (1e400), is an InputError naming the file.
  static nlohmann::json parse_text(const std::string& text, const std::string& file);

  const nlohmann::json& node() const { return *node_; }
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  bool has(const std::string& key) const { return node_->is_object() && node_->contains(key); }

  JsonReader child(const std::string& key) const;  // required object member
  JsonReader element(size_t index) const;          // array element
  size_t array_size() const;                       // requires an array

  double number(const std::string& key) const;
  double number_or(const std::string& key, double fallback) const;
  double positive_or(const std::string& key, double fallback) const;
  std::string string(const std::string& key) const;
  std::string string_or(const std::string& key, const std::string& fallback) const;
  bool boolean_or(const std::string& key, bool fallback) const;

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;
  void require_object() const;

 private:
  std::string key_path(const std::string& key) const { return path_ + "/" + key; }
  const nlohmann::json* node_;
  std::string file_, path_;
};

}  // namespace windbob
