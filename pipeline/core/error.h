#pragma once
// The one error type for bad user input: it names the file, where in it (a JSON
// path such as /runs/2/video, or a line number), and what was expected.

#include <stdexcept>
#include <string>

namespace windbob {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string where, std::string problem)
      : std::runtime_error(format(file, where, problem)),
        file_(std::move(file)),
        where_(std::move(where)),
        problem_(std::move(problem)) {}

  const std::string& file() const { return file_; }
  const std::string& where() const { return where_; }
  const std::string& problem() const { return problem_; }

 private:
  static std::string format(const std::string& file, const std::string& where,
                            const std::string& problem) {
    std::string s = file.empty() ? std::string("<input>") : file;
    if (!where.empty()) s += ": " + where;
    return s + ": " + problem;
  }
  std::string file_, where_, problem_;
};

}  // namespace windbob
