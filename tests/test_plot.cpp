// The plotting component: the gnuplot script it writes (data inline and complete, axes, undrawable curves), the
// checks before any work, and, where gnuplot is installed, an image that is a PNG and that only appears whole.
#include "roughcool/compare/plot.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fixtures.hpp"
#include "roughcool/theory/error.hpp"

using namespace roughcool;
using namespace roughcool::compare;

namespace {

/// T = tau^-2 from 1e-2 to 1e4 (six decades of tau, twelve of T), R = 0.
Plot haff_plot() {
  Plot p;
  p.title = "Haff \"law\"";
  p.provenance = Provenance::for_command("test").set("eps", 0.9);
  PlotData d{{"tau", "T", "R"}, {}};
  for (int i = 0; i <= 12; ++i) {
    const double tau = std::pow(10.0, -2.0 + 0.5 * i);
    d.rows.push_back({tau, 1.0 / (tau * tau), 0.0});
  }
  d.rows.push_back({0.0, 1.0, std::nan("")});
  p.data = {d};
  Panel panel{"T", "tau", "T", AxisScale::automatic, AxisScale::automatic};
  panel.curves = {{0, 1, 2, 0, CurveStyle::lines, "T", 1}, {0, 1, 3, 0, CurveStyle::points, "R", 2}};
  p.panels = {panel};
  return p;
}

std::string read(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("plot script: every row inline - non-finite values as NaN - log axes where the data span decades") {
  const std::string s = gnuplot_script(haff_plot(), "haff.png");
  // 14 rows of 3 numbers between the block's markers
  const auto begin = s.find("$data0 << EOD\n"), end = s.find("\nEOD\n");
  REQUIRE(begin != std::string::npos);
  REQUIRE(end != std::string::npos);
  const std::string block = s.substr(begin, end - begin);
  CHECK(count(block, "\n") == 14);
  CHECK(count(block, "NaN") == 1);
  CHECK(s.find("# $data0: 14 rows, columns tau T R") != std::string::npos);
  // tau spans 6 decades, T 12: both axes log, with power-of-ten labels
  CHECK(s.find("set logscale x\n") != std::string::npos);
  CHECK(s.find("set logscale y\n") != std::string::npos);
  CHECK(s.find("set format y '10^{%L}'") != std::string::npos);
  // R is 0 everywhere: nothing of it can be drawn on a log axis, so it is left out and the panel says so
  CHECK(s.find("using 1:3") == std::string::npos);
  CHECK(s.find("no value to draw on these log axes: R") != std::string::npos);
  // the title's quotes are escaped; the provenance is in the header; the default output is the file name
  CHECK(s.find("\"Haff \\\"law\\\"\"") != std::string::npos);
  CHECK(s.find("# eps: 0.9") != std::string::npos);
  CHECK(s.find("outfile = 'haff.png'") != std::string::npos);
}

TEST_CASE("plot script: linear axes for data within two decades - and an empty panel drawn as an empty frame") {
  Plot p;
  p.data = {{{"x", "y"}, {{1, 2}, {2, 3}, {50, 4}}}};
  Panel panel{"", "x", "y", AxisScale::automatic, AxisScale::automatic};
  panel.curves = {{0, 1, 2}};
  p.panels = {panel};
  const std::string s = gnuplot_script(p, "a.png");
  CHECK(s.find("\nset logscale") == std::string::npos);
  // a log axis asked for explicitly with no positive value: no curve, but a frame that says so
  p.data[0].rows = {{1, -1}, {2, 0}};
  p.panels[0].y_scale = AxisScale::log;
  const std::string e = gnuplot_script(p, "a.png");
  CHECK(e.find("nothing to draw") != std::string::npos);
  CHECK(e.find("$data0 using") == std::string::npos);
}

TEST_CASE("plot script: a curve naming a missing data block or column is refused") {
  Plot p = haff_plot();
  p.panels[0].curves[0].data = 1;
  CHECK_THROWS_AS(gnuplot_script(p, "a.png"), InvalidParameter);
  p = haff_plot();
  p.panels[0].curves[0].y = 4;
  CHECK_THROWS_AS(gnuplot_script(p, "a.png"), InvalidParameter);
  p = haff_plot();
  p.panels[0].curves[0].style = CurveStyle::error_bars;  // no error column
  CHECK_THROWS_AS(gnuplot_script(p, "a.png"), InvalidParameter);
}

TEST_CASE("plot target: a name without .png - a missing directory or a directory is refused before any work") {
  CHECK_THROWS_AS(check_plot_target("plot.jpg", "--plot"), InputError);
  CHECK_THROWS_AS(check_plot_target(".png", "--plot"), InputError);
  CHECK_THROWS_AS(check_plot_target("/nonexistent-dir/plot.png", "--plot"), InputError);
  const auto dir = test::fresh_dir("plot_target.png");
  CHECK_THROWS_AS(check_plot_target(dir.string(), "--plot"), InputError);
  CHECK(plot_script_path("out/fig.png") == "out/fig.gp");
}

TEST_CASE("plot: gnuplot draws a PNG - the script stays beside it - nothing temporary is left") {
  if (!gnuplot_available()) {
    WARN("gnuplot with pngcairo is not installed: the drawing is not tested here");
    return;
  }
  const auto dir = test::fresh_dir("plot_draw");
  const std::string png = (dir / "haff.png").string();
  write_plot(haff_plot(), png);
  const std::string image = read(png);
  REQUIRE(image.size() > 5000);
  CHECK(image.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
  CHECK(std::filesystem::exists(dir / "haff.gp"));
  CHECK(!std::filesystem::exists(png + ".tmp"));
  // A script gnuplot refuses: one message naming the file, and neither file is left (the old image is kept).
  Plot bad = haff_plot();
  bad.panels[0].key = "nowhere at all";
  const std::string png2 = (dir / "bad.png").string();
  std::ofstream(png2) << "old";
  try {
    write_plot(bad, png2);
    FAIL("gnuplot accepted an invalid key position");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("cannot draw '" + png2 + "': gnuplot") == 0);
  }
  CHECK(read(png2) == "old");
  CHECK(!std::filesystem::exists(dir / "bad.gp"));
  CHECK(!std::filesystem::exists(png2 + ".tmp"));
}
