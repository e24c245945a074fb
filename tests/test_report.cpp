// The report driver end to end on a small system: files are written with their metadata, and at early times,
// where the initial Maxwellian makes the Gaussian closure exact, simulation and Eq. (18) agree.
#include "roughcool/compare/report.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "roughcool/theory/error.hpp"

using namespace roughcool;

namespace {
// Scratch directories in the build tree (the tests run in their build directory), never a fixed /tmp path.
std::string scratch(const char* name) { return (std::filesystem::current_path() / name).string(); }
}  // namespace

TEST_CASE("report: a short Fig. 2 run agrees with the theory at early times and writes everything") {
  compare::ReportConfig c;
  c.N = 2000;
  c.tau_max = 2.0;
  c.replicas = 2;
  c.dsmc_N = 4000;
  c.threads = 1;
  c.plots = false;
  c.out_dir = scratch("roughcool_test_report");
  std::filesystem::remove_all(c.out_dir);
  compare::Report r(c);
  r.run();
  CHECK(r.asymptotic().phase == Phase::rough);
  // At tau <= 2 only ~1.5 collisions per particle have happened: the state is still close to the Maxwellian
  // start, so the closure error is small; statistical error of T from 2 x 2000 particles is ~1.5 %.
  for (const auto& row : r.comparison()) {
    if (row.tau == 0 || row.tau > 2.0) continue;
    CHECK(row.T_sim == Approx(row.T_theory).epsilon(0.03));
    if (row.tau >= 0.5) CHECK(row.R_sim == Approx(row.R_theory).epsilon(0.06));
    // DSMC: the same statistics argument with 2 x 4000 particles
    CHECK(row.T_dsmc == Approx(row.T_theory).epsilon(0.03));
    if (row.tau >= 0.5) CHECK(row.R_dsmc == Approx(row.R_theory).epsilon(0.06));
  }
  CHECK(r.spin().n == 2 * c.N);
  for (const char* f : {"report.md", "comparison.csv", "spin_histogram.csv", "cooling.gp", "spin_histogram.gp"})
    CHECK(std::filesystem::exists(std::filesystem::path(c.out_dir) / f));
  std::ifstream in(std::filesystem::path(c.out_dir) / "comparison.csv");
  std::stringstream ss;
  ss << in.rdbuf();
  CHECK_THAT(ss.str(), Catch::Contains("# seed: 1") && Catch::Contains("# eps: 0.9") && Catch::Contains("# version:"));
  CHECK_THAT(ss.str(), Catch::Contains("# box_length: ") && Catch::Contains("# L_over_Lc_start: ") &&
                          Catch::Contains("# L_over_Lc_hcs: "));
  std::ifstream md(std::filesystem::path(c.out_dir) / "report.md");
  std::stringstream ms;
  ms << md.rdbuf();
  CHECK_THAT(ms.str(), Catch::Contains("## Shear instability of the box") && Catch::Contains("L/L_c = "));
  std::filesystem::remove_all(c.out_dir);
}

TEST_CASE("report: bad configuration is rejected") {
  compare::ReportConfig c;
  c.out_dir = scratch("roughcool_test_report_bad");
  c.replicas = 0;
  CHECK_THROWS_AS(compare::Report(c), InvalidParameter);
  c.replicas = 1;
  c.tau_max = -1;
  CHECK_THROWS_AS(compare::Report(c), InvalidParameter);
  c.tau_max = 1;
  c.out_dir = "/proc/forbidden/report";
  CHECK_THROWS_AS(compare::Report(c), InputError);
}

TEST_CASE("report: more histogram bins than the documented limit are refused, naming the parameter") {
  compare::ReportConfig c;
  c.out_dir = scratch("roughcool_test_report_bins");
  std::filesystem::remove_all(c.out_dir);
  c.histogram_bins = compare::max_histogram_bins + 1;
  try {
    compare::Report r(c);
    FAIL("no exception");
  } catch (const InvalidParameter& e) {
    CHECK(e.name() == "histogram_bins");
  }
  c.histogram_bins = compare::max_histogram_bins;
  CHECK_NOTHROW(compare::Report(c));
  std::filesystem::remove_all(c.out_dir);
}

TEST_CASE("report: a simulation parameter out of range is refused before the output directory is made") {
  compare::ReportConfig c;
  c.out_dir = scratch("roughcool_test_report_phi");
  std::filesystem::remove_all(c.out_dir);
  c.phi = 0.9;  // above the densest simple-cubic lattice start (pi/6)
  CHECK_THROWS_AS(compare::Report(c), InvalidParameter);
  CHECK_FALSE(std::filesystem::exists(c.out_dir));
}
