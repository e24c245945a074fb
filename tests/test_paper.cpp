// roughcool paper's figure records: a record survives its JSON file (the resumption reads it back), and a file
// that is not one is refused with one line; the output directory of another run is refused without --force.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "roughcool/compare/paper.hpp"
#include "fixtures.hpp"
#include "roughcool/theory/error.hpp"

using namespace roughcool;
using namespace roughcool::compare;
namespace fs = std::filesystem;

TEST_CASE("a figure record survives its JSON") {
  FigureResult f;
  f.figure = 8;
  f.title = "t";
  f.compared = "c";
  f.verdict = verdict_differs;
  f.quantity = "R/T";
  f.statistic = "median";
  f.value = 1.5;
  f.reference = 1;
  f.sigma = 7.25;
  f.reasons = {"closure", "tail"};
  f.why = "w";
  f.paper_says = "p";
  f.as_in_paper = true;
  f.images = {"fig08.png"};
  f.notes = {"n"};
  const FigureResult g = figure_from_json(to_json(f));
  CHECK(g.figure == 8);
  CHECK(g.verdict == verdict_differs);
  CHECK(g.sigma == 7.25);
  CHECK(std::isnan(g.tolerance));  // NaN is written as null and read back as NaN
  CHECK(g.reasons == f.reasons);
  CHECK(g.images == f.images);
  CHECK(to_json(g).dump() == to_json(f).dump());
}

TEST_CASE("an undetermined record with its MD-vs-DSMC verdict survives its JSON, and has no paper comparison") {
  FigureResult f;
  f.figure = 3;
  f.verdict = verdict_undetermined;
  f.sigma = 6.3;
  f.dof = 1;
  f.critical = paper_differs_critical(1);
  f.md_vs_dsmc = verdict_undetermined;
  f.md_vs_dsmc_sigma = 3.3;
  f.md_vs_dsmc_dof = 4.5;
  f.md_vs_dsmc_quantity = "R/theory";
  f.as_in_paper.reset();
  const auto j = to_json(f);
  CHECK(j["as_in_paper"].is_null());
  CHECK(j["md_vs_dsmc"] == "undetermined");
  const FigureResult g = figure_from_json(j);
  CHECK(g.verdict == verdict_undetermined);
  CHECK_FALSE(g.as_in_paper.has_value());
  CHECK(g.md_vs_dsmc_sigma == 3.3);
  CHECK(g.dof == 1);
  CHECK(to_json(g).dump() == j.dump());
  // A theory figure has no MD-vs-DSMC verdict: null, read back as none.
  FigureResult t;
  t.verdict = verdict_agrees;
  CHECK(to_json(t)["md_vs_dsmc"].is_null());
  CHECK(figure_from_json(to_json(t)).md_vs_dsmc.empty());
  auto bad = to_json(f);
  bad["md_vs_dsmc"] = "maybe";
  CHECK_THROWS_AS(figure_from_json(bad), InputError);
}

TEST_CASE("a record with an unknown verdict or missing fields is refused") {
  FigureResult f;
  f.verdict = verdict_agrees;
  auto j = to_json(f);
  j["verdict"] = "maybe";
  CHECK_THROWS_AS(figure_from_json(j), InputError);
  CHECK_THROWS_AS(figure_from_json(nlohmann::ordered_json{{"figure", 1}}), InputError);
}

TEST_CASE("the output directory: refused when it holds files of no run, replicas out of range refused") {
  const fs::path dir = test::fresh_dir("paper_dir");
  std::ofstream(dir / "notes.txt") << "mine\n";
  PaperConfig c;
  c.quick = true;
  c.out_dir = dir.string();
  CHECK_THROWS_AS(Paper(c), InputError);
  c.force = true;
  CHECK_NOTHROW(Paper(c));
  CHECK(fs::exists(dir / "notes.txt"));  // --force never removes a user's file
  c.replicas = 1;
  CHECK_THROWS_AS(Paper(c), InvalidParameter);
  // One range, the same words as the program's help and check: 0 or [2, 64].
  for (int bad : {1, -1, 65}) {
    c.replicas = bad;
    try {
      Paper p(c);
      FAIL("replicas = " << bad << " accepted");
    } catch (const InvalidParameter& e) {
      CHECK(e.allowed() == paper_replicas_range());
    }
  }
  CHECK(paper_replicas_range() == "0 (the mode's default: 2 quick, 8 full) or an integer in [2, 64]");
  for (int good : {0, 2, 64}) CHECK(paper_replicas_allowed(good));
  fs::remove_all(dir);
}

TEST_CASE("the provenance states the packing fraction and its reading, by name") {
  PaperConfig c;
  c.quick = true;
  c.out_dir = test::scratch_file("paper_not_made").string();
  const auto diameter = Paper(c).provenance().fields();
  CHECK(diameter["phi"].get<double>() == 0.101 / 8);
  CHECK(diameter["paper_density"] == "diameter");
  CHECK_THAT(diameter["phi_reading"].get<std::string>(), Catch::Matchers::Contains("a the diameter"));
  CHECK_THAT(diameter["dsmc_phi"].get<std::string>(), Catch::Matchers::Contains("does not enter"));
  c.density = roughcool::sim::PaperDensity::radius;
  const auto radius = Paper(c).provenance().fields();
  CHECK(radius["phi"].get<double>() == 0.101);
  CHECK(radius["paper_density"] == "radius");
  CHECK_THAT(radius["phi_reading"].get<std::string>(), Catch::Matchers::Contains("a the radius"));
}

TEST_CASE("the sigma of a run with few replicas carry a caveat: the quick mode's 2 replicas are not reliable") {
  PaperConfig c;
  c.quick = true;
  c.out_dir = test::scratch_file("paper_not_made").string();
  const Paper quick(c);
  CHECK(quick.replicas() == 2);
  CHECK_FALSE(quick.sigma_reliable());
  const auto m = quick.provenance().fields();
  CHECK(m["sigma_replicas"] == 2);
  CHECK(m["sigma_reliable"] == false);
  CHECK_THAT(m["sigma_note"].get<std::string>(), Catch::Matchers::Contains("from the spread over 2 event-driven replicas"));
  CHECK_THAT(m["sigma_note"].get<std::string>(), Catch::Matchers::Contains("rough"));
  c.replicas = paper_reliable_replicas;
  const Paper enough(c);
  CHECK(enough.sigma_reliable());
  CHECK(enough.provenance().fields()["sigma_reliable"] == true);
  CHECK_THAT(enough.sigma_note(), !Catch::Matchers::Contains("rough"));
  c.quick = false;
  c.replicas = 0;
  CHECK(Paper(c).sigma_reliable());  // the full mode's 8
}

TEST_CASE("a page without plots says so above its verdict table") {
  PaperConfig c;
  c.quick = true;
  c.out_dir = test::scratch_file("paper_not_made").string();
  const auto has = [](const std::vector<PageNote>& notes, const std::string& text) {
    for (const auto& n : notes)
      if (n.text.find(text) != std::string::npos) return n.caveat;
    return false;
  };
  // Drawn: no such note.
  CHECK_FALSE(has(Paper(c).page_notes(true), "no figure is drawn"));
  // Skipped as asked (--no-plots), or no gnuplot: a caveat that names the scripts left instead.
  c.plots = false;
  CHECK(has(Paper(c).page_notes(false), "The plots were skipped as asked: no figure is drawn on this page"));
  CHECK(has(Paper(c).page_notes(false), "gnuplot figNN.gp draws figNN.png"));
  c.plots = true;
  CHECK(has(Paper(c).page_notes(false), "gnuplot was not found: no figure is drawn"));
  // The quick mode's caveat names the Student-t critical value of 2 replicas.
  CHECK(has(Paper(c).page_notes(true), "Student's t critical value for 2 replicas, 236 σ"));
}
