#include "reports/gnuplot_figure.h"
#include "pipeline/core/text_file.h"
#include "pipeline/store/storage_problem.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

namespace windbob::reports {

namespace fs = std::filesystem;

namespace {

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  if (!f) throw FigureError(path.string() + ": cannot open for writing");
  f << text;
  if (!f.flush())
    throw FigureError(path.string() + ": write failed" + store::storage_problem(path.string()));
}

bool non_empty_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && fs::file_size(p, ec) > 0;
}

std::string format_value(double v) {
  if (std::isnan(v)) return "NaN";
  return fmt::format("{:.10g}", v);
}

// Runs `executable script` with `dir` as working directory; returns the exit
// status and gnuplot's stderr.
int run_gnuplot(const std::string& executable, const fs::path& dir, const std::string& script,
                std::string* stderr_text) {
  const fs::path log = dir / (script + ".log");
  const pid_t pid = ::fork();
  if (pid < 0) throw FigureError(std::string("cannot start gnuplot: ") + std::strerror(errno));
  if (pid == 0) {
    // Child: only async-signal-safe calls until exec.
    if (::chdir(dir.c_str()) != 0) ::_exit(126);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, STDERR_FILENO);
      ::dup2(fd, STDOUT_FILENO);
      ::close(fd);
    }
    const int null_in = ::open("/dev/null", O_RDONLY);
    if (null_in >= 0) ::dup2(null_in, STDIN_FILENO);
    ::execlp(executable.c_str(), executable.c_str(), script.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR)
      throw FigureError(std::string("waiting for gnuplot: ") + std::strerror(errno));
  }
  *stderr_text = read_text_file(log);
  std::error_code ec;
  fs::remove(log, ec);
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

}  // namespace

std::string gnuplot_string(const std::string& text) {
  std::string q = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') q += '\\';
    if (c == '\n') {
      q += "\\n";
      continue;
    }
    q += c;
  }
  return q + "\"";
}

DataBlock make_block(std::string title, std::vector<std::string> names,
                     const std::vector<const std::vector<double>*>& columns) {
  if (names.size() != columns.size())
    throw FigureError("data block '" + title + "': " + std::to_string(names.size()) +
                      " names for " + std::to_string(columns.size()) + " columns");
  DataBlock b{std::move(title), std::move(names), {}};
  const std::size_t n = columns.empty() ? 0 : columns[0]->size();
  for (const auto* c : columns)
    if (c->size() != n) throw FigureError("data block '" + b.title + "': columns differ in length");
  b.rows.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    b.rows[i].reserve(columns.size());
    for (const auto* c : columns) b.rows[i].push_back((*c)[i]);
  }
  return b;
}

std::string data_file_text(const std::vector<DataBlock>& blocks) {
  std::string out;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const DataBlock& block = blocks[b];
    if (b) out += "\n\n";
    out += "# index " + std::to_string(b) + ": " + block.title + "\n#";
    for (const auto& c : block.columns) out += " " + c;
    out += "\n";
    for (const auto& row : block.rows) {
      if (row.size() != block.columns.size())
        throw FigureError("data block '" + block.title + "': a row has " +
                          std::to_string(row.size()) + " values for " +
                          std::to_string(block.columns.size()) + " columns");
      for (std::size_t i = 0; i < row.size(); ++i) {
        if (i) out += ' ';
        out += format_value(row[i]);
      }
      out += '\n';
    }
    // gnuplot refuses to plot an index that has no points; one NaN row keeps an
    // empty data set plottable (it draws nothing).
    if (block.rows.empty()) {
      for (std::size_t i = 0; i < block.columns.size(); ++i) out += i ? " NaN" : "NaN";
      out += '\n';
    }
  }
  return out;
}

std::string script_text(const FigureSpec& spec, const GnuplotOptions& options) {
  const std::string size = std::to_string(spec.width_px) + "," + std::to_string(spec.height_px);
  const std::string font = gnuplot_string(options.font);
  std::string s;
  s += "# windbob report figure '" + spec.stem + "'. Edit and run `gnuplot " + spec.stem +
       ".gp` in this folder\n# to redraw " + spec.stem + ".png and " + spec.stem + ".svg from " +
       spec.stem + ".dat.\n";
  s += "DATA = '" + spec.stem + ".dat'\n";
  s += "set encoding utf8\n";
  s += "do for [format in \"pngcairo svg\"] {\n";
  s += "  reset\n";
  s += "  if (format eq \"pngcairo\") {\n";
  s += "    set terminal pngcairo size " + size + " noenhanced font " + font + " linewidth 1.5\n";
  s += "    set output '" + spec.stem + ".png'\n";
  s += "  } else {\n";
  s += "    set terminal svg size " + size + " noenhanced font " + font +
       " linewidth 1.5 background \"white\"\n";
  s += "    set output '" + spec.stem + ".svg'\n";
  s += "  }\n";
  std::istringstream body(spec.body);
  for (std::string line; std::getline(body, line);) s += "  " + line + "\n";
  s += "  unset multiplot\n";
  s += "  set output\n";
  s += "}\n";
  return s;
}

FigureFiles render_figure(const FigureSpec& spec, const fs::path& dir,
                          const GnuplotOptions& options) {
  if (spec.stem.empty() || spec.stem.find_first_of("/'\" ") != std::string::npos)
    throw FigureError("figure stem '" + spec.stem + "' is not a plain file name");
  FigureFiles files;
  files.data = dir / (spec.stem + ".dat");
  files.script = dir / (spec.stem + ".gp");
  files.png = dir / (spec.stem + ".png");
  files.svg = dir / (spec.stem + ".svg");
  write_file(files.data, data_file_text(spec.blocks));
  write_file(files.script, script_text(spec, options));

  std::string err;
  const int rc = run_gnuplot(options.executable, dir, files.script.filename().string(), &err);
  const auto fail = [&](const std::string& problem) -> FigureError {
    std::error_code ec;
    fs::remove(files.png, ec);
    fs::remove(files.svg, ec);
    return FigureError("figure " + spec.stem + ": " + problem + (err.empty() ? "" : ":\n" + err));
  };
  if (rc == 127) throw fail("cannot run '" + options.executable + "' (is gnuplot installed?)");
  if (rc != 0) throw fail("gnuplot exited with status " + std::to_string(rc));
  if (!non_empty_file(files.png) || !non_empty_file(files.svg)) throw fail("gnuplot drew no image");
  files.gnuplot_warnings = err;
  return files;
}

}  // namespace windbob::reports
