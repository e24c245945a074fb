// Sweeps: reading materials files and grids (every bad cell named by line and column), the theory rows against the
// paper's printed boundaries and Eq. (27), tasks seeded by (point, replica) alone, resumption, and the DSMC
// classification of the late-time state against the theory's phases.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "fixtures.hpp"
#include "roughcool/compare/sweep.hpp"
#include "roughcool/theory/error.hpp"

using namespace roughcool;
using namespace roughcool::compare;

namespace {

std::string message_of(const std::string& text) {
  try {
    parse_materials(text, "m.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

std::string grid_message(const std::string& text) {
  try {
    grid_points({parse_grid_axis(text)}, Material{});
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The data rows of a results.csv (its '#' lines and header dropped), split into cells, by column name.
std::vector<std::map<std::string, std::string>> rows(const std::filesystem::path& csv) {
  std::istringstream in(read(csv));
  std::string line;
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> out;
  const auto cells = [](const std::string& l) {
    std::vector<std::string> c;
    std::stringstream s(l);
    std::string x;
    while (std::getline(s, x, ',')) c.push_back(x);
    if (!l.empty() && l.back() == ',') c.push_back("");
    return c;
  };
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header.empty()) {
      header = cells(line);
      continue;
    }
    const auto c = cells(line);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < c.size(); ++i) row[header[i]] = c[i];
    out.push_back(row);
  }
  return out;
}

double number(const std::string& s) { return std::stod(s); }

}  // namespace

TEST_CASE("A materials file: columns in any order, optional q and beta_min, comments and blank lines skipped",
          "[input]") {
  const auto p = parse_materials("# a comment\nmu,name,beta0,eps,q\n\n0.5, glass ,0.4,0.9,0.5\ninf,rubber,-0.2,0.7,0.4\n",
                                 "m.csv");
  REQUIRE(p.size() == 2);
  CHECK(p[0].name == "glass");
  CHECK(p[0].material.eps == 0.9);
  CHECK(p[0].material.mu == 0.5);
  CHECK(p[0].material.beta0 == 0.4);
  CHECK(p[0].material.q == 0.5);
  CHECK(p[0].material.beta_min == -1.0);
  CHECK(std::isinf(p[1].material.mu));
}

TEST_CASE("The floor is named beta_min or, as on the command line, beta-min, in a file's header and a grid axis",
          "[input]") {
  const auto p = parse_materials("name,eps,mu,beta0,beta-min\nglass,0.9,0.5,0.4,-0.5\n", "m.csv");
  REQUIRE(p.size() == 1);
  CHECK(p[0].material.beta_min == -0.5);
  const auto axis = parse_grid_axis("beta-min=-0.9,-0.5");
  CHECK(axis.parameter == "beta_min");
  const auto pts = grid_points({axis}, Material{0.9, 0.5, 0.3, -1, 0.4});
  REQUIRE(pts.size() == 2);
  CHECK(pts[1].material.beta_min == -0.5);
  CHECK_THROWS_WITH(parse_materials("name,eps,mu,beta0,beta_min,beta-min\n", "m.csv"),
                    Catch::Contains("the column 'beta_min' is repeated"));
}

TEST_CASE("A malformed materials file is refused naming the line and the column", "[input]") {
  const std::string h = "name,eps,mu,beta0\n";
  CHECK(message_of(h + "a,0.9,0.5,0.5\nb,0.9,abc,0.5\n") == "m.csv: line 3, column mu: 'abc' is not a number");
  CHECK(message_of(h + "a,1.5,0.5,0.5\n").rfind("m.csv: line 2, column eps: eps = 1.5 is out of range", 0) == 0);
  CHECK(message_of(h + "a,0.9,0.5\n") == "m.csv: line 2: 3 fields, the header has 4");
  CHECK(message_of(h + "a,0.9,,0.5\n") == "m.csv: line 2, column mu: the cell is empty");
  CHECK(message_of(h + "a,0.9,0.5,0.5\na,0.8,0.5,0.5\n") == "m.csv: line 3, column name: the name 'a' is used twice");
  CHECK(message_of("name,eps,mu\n").rfind("m.csv: line 1: the header has no column 'beta0'", 0) == 0);
  CHECK(message_of("name,eps,mu,beta0,colour\n").rfind("m.csv: line 1, column 5: unknown column 'colour'", 0) == 0);
  CHECK(message_of(h) == "m.csv: no materials below the header");
  CHECK(message_of("") == "m.csv: no header line (name,eps,mu,beta0[,q,beta_min])");
  CHECK(message_of(h + "a,0.9,nan,0.5\n") == "m.csv: line 2, column mu: 'nan' is not a number");
}

TEST_CASE("Grid axes: ranges include both ends, lists keep their order, the product varies the last axis fastest",
          "[input]") {
  const auto eps = parse_grid_axis("eps=0.5:0.9:3");
  REQUIRE(eps.values.size() == 3);
  CHECK(eps.values[0] == 0.5);
  CHECK(eps.values[1] == Approx(0.7).epsilon(1e-15));
  CHECK(eps.values[2] == 0.9);
  const auto mu = parse_grid_axis("mu=0.1,inf");
  const auto pts = grid_points({eps, mu}, Material{0.9, 0.5, 0.3, -1, 0.5});
  REQUIRE(pts.size() == 6);
  CHECK(pts[1].name == "eps=0.5 mu=inf");
  CHECK(pts[2].material.eps == eps.values[1]);
  CHECK(pts[2].material.mu == 0.1);
  CHECK(pts[5].material.beta0 == 0.3);  // from the base material
  CHECK(pts[5].material.q == 0.5);
}

TEST_CASE("A malformed grid is refused naming the axis and the field", "[input]") {
  CHECK(grid_message("eps=0.5:x:3").find("grid axis 'eps=0.5:x:3': field HI = 'x' is not a finite number") == 0);
  CHECK(grid_message("eps=0.5:0.9:2.5").find("grid axis 'eps=0.5:0.9:2.5': field N = '2.5' is not an integer") == 0);
  CHECK(grid_message("eps=0.9:0.5:3").find("field HI = '0.5' is not above LO") != std::string::npos);
  CHECK(grid_message("eps=0.5:1.5:3").find("grid axis 'eps=0.5:1.5:3': eps = 1.5 is out of range") == 0);
  CHECK(grid_message("colour=1,2").find("unknown parameter 'colour'") != std::string::npos);
  CHECK(grid_message("mu=0.1,,0.2").find("value 2 = '' is not a number") != std::string::npos);
  CHECK(grid_message("mu").find("no '='") != std::string::npos);
  CHECK_THROWS_WITH(grid_points({parse_grid_axis("mu=1"), parse_grid_axis("mu=2")}, Material{}),
                    Catch::Contains("the parameter mu has an axis already"));
}

TEST_CASE("Grid errors carry the axis and the reason apart, and name no command-line option", "[input]") {
  try {
    grid_points({parse_grid_axis("eps=0.5:1.5:3")}, Material{});
    FAIL("an axis out of range was accepted");
  } catch (const GridError& e) {
    CHECK(e.axis() == "eps=0.5:1.5:3");
    CHECK(e.reason().find("eps = 1.5 is out of range") == 0);
    CHECK(std::string(e.what()).find("--") == std::string::npos);
  }
  try {
    grid_points({}, Material{});
    FAIL("an empty grid was accepted");
  } catch (const GridError& e) {
    CHECK(e.axis().empty());
    CHECK(std::string(e.what()) == "grid: no axis given");
  }
}

TEST_CASE("Theory sweep rows against the paper's printed boundaries, Eq. (27) and Eq. (24)") {
  const auto dir = test::fresh_dir("sweep_theory");
  SweepConfig c;
  c.out_dir = (dir / "out").string();
  // Herbst, Huthmann & Zippelius, Granular Matter 2, 211 (2000): captions of Fig. 5 (eps 0.9, beta0 0.5: mu1 =
  // 0.10237, mu2 = 0.22942) and Fig. 8 (eps 0.87, beta0 0.43: mu1 = 0.14349, mu2 = 0.26366). The mu values put one
  // point in each phase by the definition of the phases (mu < mu1 smooth, mu1 < mu < mu2 intermediate, above rough).
  const auto pts = parse_materials(
      "name,eps,mu,beta0\nfig5-smooth,0.9,0.05,0.5\nfig5-intermediate,0.9,0.15,0.5\nfig8-rough,0.87,0.5,0.43\n"
      "fig8-inf,0.87,inf,0.43\n", "m.csv");
  Sweep s(c, pts);
  for (const auto t : s.prepare()) s.record(t, s.compute(t));
  s.finish();
  const auto r = rows(dir / "out" / "results.csv");
  REQUIRE(r.size() == 4);
  CHECK(std::abs(number(r[0].at("mu1")) - 0.10237) < 5e-6);
  CHECK(std::abs(number(r[0].at("mu2")) - 0.22942) < 5e-6);
  CHECK(std::abs(number(r[2].at("mu1")) - 0.14349) < 5e-6);
  CHECK(std::abs(number(r[2].at("mu2")) - 0.26366) < 5e-6);
  for (const auto& row : r) CHECK(number(row.at("mu2")) == Approx(std::sqrt((1 - number(row.at("eps"))) / (1 + number(row.at("eps"))))).epsilon(1e-15));
  CHECK(r[0].at("phase") == "smooth");
  CHECK(r[0].at("k1").empty());
  CHECK(r[1].at("phase") == "intermediate");
  CHECK(r[1].at("stability1") == "stable");
  CHECK(r[1].at("stability2") == "unstable");
  CHECK(r[1].at("critical_ratio") == r[1].at("k2"));  // the unstable zero separates the basins
  CHECK(number(r[1].at("k1")) < number(r[1].at("k2")));
  CHECK(r[2].at("phase") == "rough");
  CHECK(r[2].at("k2").empty());
  // mu = inf: Eq. (24), written out here: k = X + sqrt(X^2 + 1) with eta0 = q (1 + beta0) / (2 (1 + q)).
  const double q = 0.4, e = q * (1 + 0.43) / (2 * (1 + q)), eps = 0.87;
  const double X = q / (2 * e * e) * ((1 - eps * eps) / 4 + e * e * (1 - q * q) / (q * q) - e * (1 - q) / q);
  CHECK(number(r[3].at("k1")) == Approx(X + std::sqrt(X * X + 1)).epsilon(1e-12));
  // Provenance in the table's header.
  const std::string text = read(dir / "out" / "results.csv");
  CHECK(text.find("# command: sweep\n") != std::string::npos);
  CHECK(text.find("# engine: theory\n") != std::string::npos);
}

TEST_CASE("A task's result depends on its point and replica only, not on the number of replicas") {
  const auto dir = test::fresh_dir("sweep_seeds");
  SweepConfig c;
  c.engine = SweepEngine::dsmc;
  c.N = 200;
  c.tau_max = 5;
  c.seed = 7;
  c.out_dir = (dir / "a").string();
  const auto pts = grid_points({parse_grid_axis("mu=0.2,0.8")}, Material{});
  c.replicas = 2;
  const Sweep two(c, pts);
  c.replicas = 3;
  const Sweep three(c, pts);
  // Point 1, replica 1: task 3 of the first, task 4 of the second.
  const std::string a = two.compute(3), b = three.compute(4);
  CHECK(a.substr(a.find('\n')) == b.substr(b.find('\n')));  // all but the "task: N" line
  CHECK(two.compute(2) != two.compute(3));                    // replicas differ
}

TEST_CASE("A stopped sweep resumes: finished tasks are skipped and the table is the one of an uninterrupted run") {
  const auto dir = test::fresh_dir("sweep_resume");
  SweepConfig c;
  c.engine = SweepEngine::dsmc;
  c.N = 200;
  c.tau_max = 5;
  c.replicas = 2;
  const auto pts = grid_points({parse_grid_axis("mu=0.2,0.8")}, Material{});
  c.out_dir = (dir / "whole").string();
  const Sweep whole(c, pts);
  for (const auto t : whole.prepare()) whole.record(t, whole.compute(t));
  whole.finish();
  c.out_dir = (dir / "parts").string();
  const Sweep parts(c, pts);
  auto pending = parts.prepare();
  REQUIRE(pending.size() == 4);
  parts.record(pending[2], parts.compute(pending[2]));
  CHECK_THROWS_WITH(parts.finish(), Catch::Contains("the result of task 0 (point 'mu=0.2', replica 0) is missing"));
  pending = parts.prepare();
  CHECK(pending == std::vector<std::size_t>{0, 1, 3});
  for (const auto t : pending) parts.record(t, parts.compute(t));
  CHECK(parts.prepare().empty());
  parts.finish();
  CHECK(read(dir / "parts" / "results.csv") == read(dir / "whole" / "results.csv"));
  // Another sweep in the same directory is refused, not mixed in.
  c.seed = 2;
  CHECK_THROWS_WITH(Sweep(c, pts).prepare(), Catch::Contains("holds a different sweep"));
}

TEST_CASE("DSMC classifies the late-time R/T as the theory's phases predict (smooth: growing, rough: bounded)") {
  // eps = 0.9, beta0 = 0.5: mu1 = 0.10237, mu2 = 0.22942 (paper Fig. 5). mu = 0.02 is deep in the smooth phase:
  // T decays like Haff's law while R nearly stays, so d log R/T / d log tau -> 2 late; mu = 0.8 is rough: R/T
  // tends to its stationary value, growth -> 0. The threshold 0.5 lies far from both.
  const auto dir = test::fresh_dir("sweep_dsmc_phase");
  SweepConfig c;
  c.engine = SweepEngine::dsmc;
  c.N = 1000;
  c.tau_max = 2000;
  c.R0 = 1;
  c.out_dir = (dir / "out").string();
  const Sweep s(c, grid_points({parse_grid_axis("mu=0.02,0.8")}, Material{0.9, 0.5, 0.5, -1, 0.4}));
  for (const auto t : s.prepare()) s.record(t, s.compute(t));
  s.finish();
  const auto r = rows(dir / "out" / "results.csv");
  REQUIRE(r.size() == 2);
  CHECK(r[0].at("theory_phase") == "smooth");
  CHECK(r[0].at("simulated") == "growing");
  CHECK(number(r[0].at("R_over_T_growth")) > 1.0);
  CHECK(r[1].at("theory_phase") == "rough");
  CHECK(r[1].at("simulated") == "bounded");
  CHECK(std::abs(number(r[1].at("R_over_T_growth"))) < 0.2);
  CHECK(r[0].at("agree") == "yes");
  CHECK(r[1].at("agree") == "yes");
  CHECK(r[0].at("T_se").empty());  // one replica: no standard error
}

TEST_CASE("The simulated phase diagram carries the tail theory's prediction per point") {
  // Fig. 8 material (eps 0.87, beta0 0.43) at mu = 0 (no torque: no answer), 0.25 (finite mu, no floor: spins above
  // a threshold escape) and inf (constant beta: none escape). The escape fraction is the chi-squared (3 degrees of
  // freedom) tail of a Maxwellian spin above the threshold u_c (units of the rms spin): P(chi2_3 > 3 u_c^2) =
  // erfc(sqrt(x/2)) + sqrt(2x/pi) exp(-x/2), x = 3 u_c^2. A typical sample of N = 300 has its largest spin at the
  // quantile 1 - 0.5/N, far below a threshold that only a share ~1e-8 exceeds: no crossover in it, and the
  // prediction with the tail is the Gaussian theory's.
  const auto dir = test::fresh_dir("sweep_dsmc_tail");
  SweepConfig c;
  c.engine = SweepEngine::dsmc;
  c.N = 300;
  c.tau_max = 20;
  c.out_dir = (dir / "out").string();
  const Sweep s(c, grid_points({parse_grid_axis("mu=0,0.25,inf")}, Material{0.87, 0.5, 0.43, -1, 0.4}));
  for (const auto t : s.prepare()) s.record(t, s.compute(t));
  s.finish();
  const auto r = rows(dir / "out" / "results.csv");
  REQUIRE(r.size() == 3);
  CHECK(r[0].at("tail_escapes") == "undefined");
  CHECK(r[0].at("tail_threshold").empty());
  CHECK(r[1].at("tail_escapes") == "yes");
  const double uc = number(r[1].at("tail_threshold")), x = 3 * uc * uc;
  CHECK(uc > 1.0);
  CHECK(number(r[1].at("tail_escape_fraction")) ==
        Approx(std::erfc(std::sqrt(x / 2)) + std::sqrt(2 * x / std::numbers::pi) * std::exp(-x / 2)).epsilon(1e-8));
  CHECK(number(r[1].at("tail_escape_fraction")) < 0.5 / 300);
  CHECK(number(r[1].at("tail_crossover_time")) > c.tau_max);
  CHECK(r[1].at("tail_crossover_time_N").empty());
  CHECK(r[2].at("tail_escapes") == "no");
  CHECK(r[2].at("tail_crossover_time").empty());
  for (const auto& row : r) {
    CHECK(row.at("tail_expected") == row.at("expected"));
    CHECK(row.at("tail_agree") == row.at("agree"));
  }
  // The phase-diagram plot marks the points where the tail theory has spins escape.
  SweepConfig p = c;
  p.plot = true;
  p.force = true;
  const Sweep sp(p, grid_points({parse_grid_axis("mu=0,0.25,inf")}, Material{0.87, 0.5, 0.43, -1, 0.4}));
  for (const auto t : sp.prepare()) sp.record(t, sp.compute(t));
  sp.finish();
  CHECK_THAT(read(dir / "out" / "phase_diagram.gp"), Catch::Contains("tail theory: spins escape"));
}
