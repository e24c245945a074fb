#pragma once
// The paper's Figs. 1-10 in one run (docs/paper.md): each figure computed again (theory, and the event-driven
// simulation and DSMC where the paper has simulations), drawn by gnuplot, and judged by a computed verdict: does
// the theory agree with what it is compared with, by how many standard deviations, and if not, which measured
// diagnostic says why (closure: DSMC differs from the theory too; space: the event-driven gas went
// inhomogeneous; tail: a few fast spinners hold the rotational energy). The figures are written to one HTML page
// (index.html, images beside it) and report.md; each finished figure is kept (figNN.json), so an interrupted run
// resumes where it stopped.
//   Paper p(config); p.run(progress);   // p.figures(), p.json()
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "roughcool/sim/simulation.hpp"
#include "roughcool/theory/provenance.hpp"

namespace roughcool::compare {

/// A comparison agrees when its deviation is at most this many standard deviations (standard errors).
inline constexpr double paper_agree_sigma = 3.0;
/// It differs when its deviation is beyond the critical value of Student's t with the degrees of freedom of its
/// spread at the two-sided level of paper_agree_sigma normal deviations (erfc(3 / sqrt 2) = 0.0027): 235.8 standard
/// errors for 2 replicas, 19.2 for 3, 4.53 for 8, approaching 3 as the replicas grow (paper_differs_critical).
/// Between the two it is undetermined: too few replicas to tell.
/// R is judged by its median over replicas (and the spread of the median) when fast spinners hold more than
/// this share of the rotational energy: then the mean follows one or two spheres of one replica.
inline constexpr double paper_median_share = 0.1;
/// The reason "tail": fast spinners hold more than this share of the rotational energy.
inline constexpr double paper_tail_share = 0.5;
/// The standard deviations of the simulated figures come from the spread over replicas; below this many
/// event-driven replicas (the quick mode has 2) they are rough, and the page, report.md and the JSON say so.
inline constexpr int paper_reliable_replicas = 8;
/// The theory figures check a printed number of the paper to half a unit of its last printed digit (5 digits).
inline constexpr double paper_printed_tolerance = 5e-6;

/// The verdicts a figure can have.
inline constexpr const char* verdict_agrees = "agrees";
inline constexpr const char* verdict_differs = "differs";
inline constexpr const char* verdict_undetermined = "undetermined";

/// The two-sided probability of a normal deviation beyond paper_agree_sigma: erfc(3 / sqrt 2) = 0.0027.
double paper_differs_probability();
/// The number of standard errors beyond which a deviation with `dof` degrees of freedom differs: the Student-t
/// quantile at 1 - paper_differs_probability() / 2 (inf for dof <= 0; paper_agree_sigma for dof = inf).
double paper_differs_critical(double dof);
/// agrees (sigmas <= paper_agree_sigma), differs (sigmas > paper_differs_critical(dof)), undetermined between; a
/// NaN deviation (no spread to judge it by) is undetermined.
const char* paper_verdict(double sigmas, double dof);

/// Replicas of every simulation at the most.
inline constexpr int paper_max_replicas = 64;
/// The replicas a run takes: 0 (the mode's default) or [2, paper_max_replicas] (a spread needs two).
bool paper_replicas_allowed(int replicas);
/// The allowed values of PaperConfig::replicas in words, the same in the library's error and the program's help.
std::string paper_replicas_range();

struct PaperConfig {
  bool quick = false;          ///< the short version (about 40 s of CPU): fewer replicas, shorter runs
  int replicas = 0;            ///< paper_replicas_range(): 0 is the mode's default (quick 2, full 8)
  std::uint64_t seed = 1;
  /// The reading of the paper's density the simulations run at (docs/compare.md): diameter, phi = 0.012625, or
  /// radius, phi = 0.101.
  sim::PaperDensity density = sim::PaperDensity::diameter;
  int threads = 0;             ///< threads for the replicas, 0 = all cores
  std::string out_dir;         ///< the page, report.md, images and runs
  bool force = false;          ///< replace another run's files in out_dir
  bool plots = true;           ///< run gnuplot (the page then has its images)
};

/// One figure: what was compared, the verdict and why.
struct FigureResult {
  int figure = 0;
  std::string title;            ///< what the figure shows
  std::string compared;         ///< the theory against what
  std::string verdict;          ///< verdict_agrees, verdict_differs or verdict_undetermined
  std::string quantity;         ///< the quantity the verdict is on
  std::string statistic;        ///< "mean", "median", "max |difference|", ...
  double value = std::numeric_limits<double>::quiet_NaN();      ///< the measured quantity
  double reference = std::numeric_limits<double>::quiet_NaN();  ///< what it is compared with
  double sigma = std::numeric_limits<double>::quiet_NaN();      ///< |value - reference| / spread; NaN: no spread
  double tolerance = std::numeric_limits<double>::quiet_NaN();  ///< absolute tolerance where there is no spread
  double dof = std::numeric_limits<double>::quiet_NaN();        ///< degrees of freedom of the spread behind sigma
  double critical = std::numeric_limits<double>::quiet_NaN();   ///< paper_differs_critical(dof)
  /// Simulated figures: event-driven MD against DSMC by the same rule (worst of T and R); empty elsewhere.
  std::string md_vs_dsmc;
  double md_vs_dsmc_sigma = std::numeric_limits<double>::quiet_NaN();
  double md_vs_dsmc_dof = std::numeric_limits<double>::quiet_NaN();     ///< Welch-Satterthwaite
  double md_vs_dsmc_critical = std::numeric_limits<double>::quiet_NaN();
  std::string md_vs_dsmc_quantity;  ///< "T/theory", "R/theory (beta_min = -0.9)", ...
  std::vector<std::string> reasons;  ///< of a difference, each from a measured diagnostic: closure, space, tail
                                     ///< (or "the paper's label" where a printed number belongs to another symbol)
  std::string why;              ///< the reasons with their numbers
  std::string paper_says;       ///< what the paper reports for the figure
  /// The verdict is what the paper reports; none when the verdict is undetermined.
  std::optional<bool> as_in_paper = true;
  std::vector<std::string> images;  ///< file names in out_dir
  std::vector<std::string> notes;   ///< paragraphs of the figure's section (plain text)
  /// Tables of the figure's section: [{"caption": s, "header": [s...], "rows": [[s...]...]}]
  nlohmann::ordered_json tables = nlohmann::ordered_json::array();
  nlohmann::ordered_json details = nlohmann::ordered_json::object();  ///< every measured number
};

nlohmann::ordered_json to_json(const FigureResult& f);
FigureResult figure_from_json(const nlohmann::ordered_json& j);

/// Progress messages ("fig. 8: event-driven, 8 replicas to tau = 1e6 ...").
using PaperProgress = std::function<void(const std::string&)>;

/// A paragraph above the verdict table of the page and report.md; a caveat is marked as one.
struct PageNote {
  bool caveat = false;
  std::string text;
};

class Paper {
 public:
  /// Checks every option and the output directory (InvalidParameter, InputError) before anything is written:
  /// a directory that holds another run's files (or files of no run) is refused unless `force`.
  explicit Paper(PaperConfig config);

  /// Computes every figure not yet kept in out_dir, then writes index.html and report.md.
  void run(const PaperProgress& progress = {});

  const PaperConfig& config() const { return c_; }
  int replicas() const;
  /// Whether the sigma of the simulated figures rest on at least paper_reliable_replicas replicas.
  bool sigma_reliable() const { return replicas() >= paper_reliable_replicas; }
  /// What the sigma rest on, and (below paper_reliable_replicas) that they are rough.
  std::string sigma_note() const;
  const std::vector<FigureResult>& figures() const { return figures_; }
  /// Parameters, packing fraction and its reading, seeds, methods, tolerances, version.
  Provenance provenance() const;
  /// {"figures": [...], "meta": provenance}
  nlohmann::ordered_json json() const;
  /// The paragraphs above the verdict table: the packing fraction and its reading, the caveat on the sigma of few
  /// replicas, and, when `drawn` is false, that the page has no images (skipped as asked, or no gnuplot).
  std::vector<PageNote> page_notes(bool drawn) const;
  /// Figures taken from an earlier, interrupted run of the same parameters.
  int resumed() const { return resumed_; }

 private:
  PaperConfig c_;
  std::vector<FigureResult> figures_;
  int resumed_ = 0;
};

}  // namespace roughcool::compare
