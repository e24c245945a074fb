#pragma once
// Analysis of existing snapshots (docs/analyze.md): how far the gas is from the homogeneous cooling state the
// theory assumes. Velocity statistics (kurtosis, Sonine coefficients, translation-rotation alignment), the
// distribution of ln|omega| against a log-normal and a Maxwellian, the census of fast spinners and whether the
// same spheres stay the fastest, and, for snapshots with positions, the spatial structure (coarse-grained flow,
// velocity modes and density at the smallest wave vectors, cell density variance, local temperature).
#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "roughcool/sim/snapshot.hpp"

namespace roughcool::compare {

/// Cells per side of the grid of the spatial analysis: [min_analyze_grid, max_analyze_grid] (a grid of 100^3
/// cells holds about one particle per cell at N = 1e6; finer grids measure nothing but noise).
inline constexpr int min_analyze_grid = 2, max_analyze_grid = 100;

/// A sphere is a fast spinner when |omega| exceeds this many times the median |omega| (its rotational energy is
/// 100 times the median one); a Maxwellian has such a sphere with probability 5e-49.
inline constexpr double fast_spinner_factor = 10.0;
/// The "top spinners" whose identity is followed between snapshots: this fraction of N (at least one sphere).
inline constexpr double top_spinner_fraction = 1e-3;

/// `homogeneous` holds when all three quantities stay below these bounds.
inline constexpr double homogeneous_max_flow_fraction = 0.05;
inline constexpr double homogeneous_max_density_variance = 2.0;
inline constexpr double homogeneous_max_S_kmin = 3.0;

struct AnalyzeOptions {
  int grid = 4;  ///< cells per side for the spatial analysis, [min_analyze_grid, max_analyze_grid]
};
/// InvalidParameter "grid" outside [min_analyze_grid, max_analyze_grid].
void validate(const AnalyzeOptions& o);

/// Velocity statistics of c = v - <v> (velocities about their mean) and s = omega (spins as they are).
struct VelocityStatistics {
  double v_kurtosis = 0;    ///< <c_x^4>/<c_x^2>^2 averaged over x, y, z; Gaussian: 3
  double w_kurtosis = 0;    ///< the same for s
  double a20 = 0;           ///< 3/5 <c^4>/<c^2>^2 - 1
  double a02 = 0;           ///< 3/5 <s^4>/<s^2>^2 - 1
  double a11 = 0;           ///< <c^2 s^2>/(<c^2><s^2>) - 1
  double p2_alignment = 0;  ///< <P2(c^ . s^)> = <(3 cos^2 - 1)/2>; independent isotropic: 0
};

/// The distribution of |omega|.
struct SpinDistribution {
  std::size_t n = 0;              ///< spheres with omega != 0 (the KS samples)
  double lognormal_mu = 0;        ///< mean of ln|omega|
  double lognormal_sigma = 0;     ///< standard deviation of ln|omega| (maximum likelihood)
  double lognormal_ks = 0;        ///< KS distance of ln|omega| from the normal law of that mean and deviation
  double lognormal_ks_critical = 0;  ///< its 5 % critical value, mean and deviation estimated (Stephens 1974)
  double median = 0;              ///< median |omega| over all N spheres
  double maxwellian_ks = 0;       ///< KS distance from the Maxwell law whose median is the sample's
  double maxwellian_ks_critical = 0; ///< 5 % critical value of a fully specified law (conservative here)
  double fast_spinner_share = 0;  ///< share of sum |omega|^2 held by spheres with |omega| > fast_spinner_factor * median
  std::size_t fast_spinner_count = 0;
  bool lognormal_consistent() const { return lognormal_ks < lognormal_ks_critical; }
  bool maxwellian_consistent() const { return maxwellian_ks < maxwellian_ks_critical; }
};

/// Spatial structure on a grid of n^3 cells and at the three smallest wave vectors 2 pi/L e_d.
struct SpatialStatistics {
  int grid = 0;
  double flow_energy_fraction = 0;        ///< energy of the cell-mean flow over the thermal energy, noise subtracted
  double flow_energy_fraction_noise = 0;  ///< standard deviation of that estimate for independent Gaussian velocities
  double transverse_mode_energy = 0;      ///< <|J_T(k)|^2>/(2 N T) at |k| = 2 pi/L; equipartition: 1
  double longitudinal_mode_energy = 0;    ///< <|J_L(k)|^2>/(N T); equipartition: 1
  double S_kmin = 0;                      ///< <|rho(k)|^2>/N at |k| = 2 pi/L; ideal gas: 1
  double cell_density_variance = 0;       ///< variance of cell counts over that of independent positions; ideal: 1
  double local_temperature_ratio = 0;     ///< temperature about the local (cell) flow over the global one
  bool homogeneous = false;               ///< the three bounds above hold
  std::vector<std::string> inhomogeneous_by;  ///< the quantities above their bound
};

struct SnapshotAnalysis {
  std::string file;
  double tau = 0;
  std::size_t N = 0;
  VelocityStatistics velocity;
  std::optional<SpinDistribution> spin;        ///< none when half the spheres or more do not spin (smooth spheres)
  std::optional<SpatialStatistics> spatial;    ///< none without positions (DSMC)
  std::vector<std::uint64_t> top_spinners;     ///< ids of the top_spinner_fraction * N largest |omega|, fastest first
};

/// Identity persistence of the top spinners: for consecutive snapshots (in tau) of one run, the share of the
/// top spinners of the earlier one that are top spinners of the later one.
struct Persistence {
  std::size_t pairs = 0;     ///< snapshot pairs compared (0: no two snapshots of one run)
  std::size_t top = 0;       ///< top spinners per snapshot
  double mean = 0, se = 0;   ///< over the pairs (se: 0 for one pair)
  double chance = 0;         ///< the share expected if the top spinners were drawn at random: top / N
};

struct Analysis {
  std::vector<SnapshotAnalysis> snapshots;
  Persistence persistence;
  int grid = 0;
};

/// One snapshot. Throws InvalidParameter for a grid outside its range.
SnapshotAnalysis analyze_snapshot(const sim::Snapshot& s, const AnalyzeOptions& o, const std::string& file = "");

/// Several snapshots, which must match (same N, q, material, model and density; all with positions or none):
/// InputError naming the first file that does not. `files` names them in messages.
Analysis analyze_snapshots(const std::vector<sim::Snapshot>& snaps, const std::vector<std::string>& files,
                           const AnalyzeOptions& o);

/// The analysis as one JSON object (docs/analyze.md): every quantity, with several snapshots their mean and a
/// `<name>_se` sibling (standard error over the snapshots); quantities that do not apply are strings saying why.
nlohmann::ordered_json analysis_json(const Analysis& a);

/// The packing fraction of a snapshot's run: with positions, the snapshot's own; without (the binary format of
/// earlier versions), the `phi` its provenance records for an event-driven run; none for DSMC, whose homogeneous
/// gas has no packing fraction, or where nothing records it. `note` says which, in words.
struct SnapshotPackingFraction {
  std::optional<double> phi;
  std::string note;
};
SnapshotPackingFraction packing_fraction_of(const sim::Snapshot& s);

/// |sum_i exp(-i k.r_i)|^2 / N for k = 2 pi/L (kx, ky, kz): the static structure factor at one wave vector.
double structure_factor(std::span<const double> r, double L, std::array<int, 3> k);

/// 5 % critical values of the KS distance for n samples (Stephens, J. Am. Stat. Assoc. 69 (1974) 730, Table 1A):
/// a fully specified law, and a normal law whose mean and variance were estimated from the sample.
double ks_critical_specified(std::size_t n);
double ks_critical_normal_estimated(std::size_t n);

}  // namespace roughcool::compare
