#pragma once
// One report figure drawn by gnuplot: its data file, its script and the PNG and
// SVG the script draws, all side by side, so a user can restyle the figure by
// editing the script and running `gnuplot NAME.gp` in that folder.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace windbob::reports {

// gnuplot could not be started, failed on the script, or drew nothing. The
// message names the figure and carries gnuplot's own error output.
class FigureError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One data set of a figure: a block of the data file, selected in the script
// with `DATA index i` (i = the block's position). NaN values are written as
// "NaN", which gnuplot leaves out, so a line has a gap where data is missing.
struct DataBlock {
  std::string title;                      // a comment line above the block
  std::vector<std::string> columns;       // names with units, e.g. "t_s"
  std::vector<std::vector<double>> rows;  // each as long as `columns`
};

// A block from columns of equal length (column-major input, as figures hold it).
DataBlock make_block(std::string title, std::vector<std::string> names,
                     const std::vector<const std::vector<double>*>& columns);

struct FigureSpec {
  std::string stem;  // file names: STEM.dat, STEM.gp, STEM.png, STEM.svg
  int width_px = 1200;
  int height_px = 800;
  std::vector<DataBlock> blocks;
  // gnuplot commands that draw the figure once the terminal is set (they may use
  // multiplot). DATA is the name of the data file. Text is not "enhanced", so
  // run ids with underscores print as they are.
  std::string body;
};

struct FigureFiles {
  std::filesystem::path png, svg, data, script;
  std::string gnuplot_warnings;  // gnuplot's stderr when it succeeded anyway
};

struct GnuplotOptions {
  std::string executable = "gnuplot";
  std::string font = "DejaVu Sans,13";
};

// The data file's text: per block a comment title, a comment column header,
// rows at 10 significant digits, blocks separated by two blank lines.
std::string data_file_text(const std::vector<DataBlock>& blocks);

// The whole script: DATA, then once per output format the terminal, `body`
// and closing the output.
std::string script_text(const FigureSpec& spec, const GnuplotOptions& options = {});

// Writes STEM.dat and STEM.gp into `dir` (which must exist), runs gnuplot there
// and checks that both images exist and are not empty. Throws FigureError (and
// removes the partial images) otherwise.
FigureFiles render_figure(const FigureSpec& spec, const std::filesystem::path& dir,
                          const GnuplotOptions& options = {});

// Quotes text for a gnuplot string literal ("…" with \ and " escaped).
std::string gnuplot_string(const std::string& text);

}  // namespace windbob::reports
