// The figure machinery against gnuplot itself: images of the requested size,
// the data file as promised, and clear errors when gnuplot fails.

#include "reports/gnuplot_figure.h"
#include "tests/support/scratch_dir.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace windbob::reports {
namespace {

namespace fs = std::filesystem;

class GnuplotFigureTest : public test_support::ScratchDirTest {
 protected:
};

// Width and height from a PNG's IHDR chunk (bytes 16..23, big-endian).
std::pair<int, int> png_size(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  unsigned char b[24] = {};
  f.read(reinterpret_cast<char*>(b), sizeof b);
  if (std::string(reinterpret_cast<char*>(b) + 1, 3) != "PNG") return {-1, -1};
  const auto be = [&](int i) {
    return (b[i] << 24) | (b[i + 1] << 16) | (b[i + 2] << 8) | b[i + 3];
  };
  return {be(16), be(20)};
}

FigureSpec sine_figure() {
  std::vector<double> t, y;
  for (int i = 0; i <= 50; ++i) {
    t.push_back(i * 0.1);
    y.push_back(i == 25 ? NAN : std::sin(i * 0.1));
  }
  FigureSpec spec;
  spec.stem = "sine";
  spec.width_px = 640;
  spec.height_px = 400;
  spec.blocks.push_back(make_block("a sine", {"t_s", "y_m"}, {&t, &y}));
  spec.body =
      "set xlabel \"time t (s)\"\nset ylabel \"y (m)\"\n"
      "plot DATA index 0 using 1:2 with lines title \"run_1 sine\"\n";
  return spec;
}

TEST_F(GnuplotFigureTest, DrawsPngOfTheRequestedSizeAndSvgBesideDataAndScript) {
  const FigureFiles f = render_figure(sine_figure(), scratch_.path());
  EXPECT_EQ(png_size(f.png), std::make_pair(640, 400));
  std::ifstream svg(f.svg);
  std::stringstream s;
  s << svg.rdbuf();
  EXPECT_NE(s.str().find("<svg"), std::string::npos);
  EXPECT_NE(s.str().find("width=\"640\""), std::string::npos);
  EXPECT_EQ(s.str().find("<script"), std::string::npos) << "no scripts in a figure";
  EXPECT_NE(s.str().find("run_1 sine"), std::string::npos) << "text is not 'enhanced'";
  EXPECT_TRUE(fs::exists(f.data));
  EXPECT_TRUE(fs::exists(f.script));
  EXPECT_FALSE(fs::exists(scratch_.path() / "sine.gp.log"));

  // The script redraws the figure on its own, as the page promises users.
  fs::remove(f.png);
  ASSERT_EQ(std::system(("cd '" + scratch_.path().string() + "' && gnuplot sine.gp").c_str()), 0);
  EXPECT_EQ(png_size(f.png), std::make_pair(640, 400));
}

TEST_F(GnuplotFigureTest, DataFileHasTitledBlocksAndNaNForMissingValues) {
  FigureSpec spec = sine_figure();
  std::vector<double> a{1, 2}, b{3.5, NAN};
  spec.blocks.push_back(make_block("second", {"a", "b"}, {&a, &b}));
  spec.blocks.push_back(DataBlock{"empty", {"x", "y"}, {}});
  const std::string text = data_file_text(spec.blocks);
  EXPECT_NE(text.find("# index 0: a sine\n# t_s y_m\n0 0\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\n\n\n# index 1: second\n# a b\n1 3.5\n2 NaN\n"), std::string::npos);
  EXPECT_NE(text.find("# index 2: empty\n# x y\nNaN NaN\n"), std::string::npos);
  std::vector<double> shorter{1};
  EXPECT_THROW(make_block("bad", {"a", "b"}, {&a, &shorter}), FigureError);
}

TEST_F(GnuplotFigureTest, ScriptErrorIsAFigureErrorWithGnuplotsMessageAndNoImages) {
  FigureSpec spec = sine_figure();
  spec.body = "plot DATA index 0 using 1:2 with pointz\n";
  try {
    render_figure(spec, scratch_.path());
    FAIL() << "no error";
  } catch (const FigureError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("figure sine"), std::string::npos) << m;
    EXPECT_NE(m.find("status 1"), std::string::npos) << m;
    EXPECT_NE(m.find("sine.gp"), std::string::npos) << m;  // gnuplot names script and line
  }
  EXPECT_FALSE(fs::exists(scratch_.path() / "sine.png"));
  EXPECT_FALSE(fs::exists(scratch_.path() / "sine.svg"));
}

TEST_F(GnuplotFigureTest, MissingGnuplotIsAClearError) {
  GnuplotOptions o;
  o.executable = "/nonexistent/gnuplot";
  try {
    render_figure(sine_figure(), scratch_.path(), o);
    FAIL() << "no error";
  } catch (const FigureError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot run '/nonexistent/gnuplot'"), std::string::npos)
        << e.what();
  }
}

TEST_F(GnuplotFigureTest, StringsAreQuotedForGnuplot) {
  EXPECT_EQ(gnuplot_string("a \"b\" \\ c"), "\"a \\\"b\\\" \\\\ c\"");
  FigureSpec spec = sine_figure();
  spec.stem = "bad name";
  EXPECT_THROW(render_figure(spec, scratch_.path()), FigureError);
}

}  // namespace
}  // namespace windbob::reports
