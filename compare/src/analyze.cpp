#include "roughcool/compare/analyze.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <boost/math/special_functions/erf.hpp>
#include <boost/math/special_functions/gamma.hpp>
#include <cmath>
#include <complex>
#include <map>
#include <numbers>
#include <numeric>
#include <tuple>

#include "roughcool/theory/error.hpp"
#include "roughcool/theory/provenance.hpp"

namespace roughcool::compare {

namespace {

using Json = nlohmann::ordered_json;

struct Vec {
  double x[3];
  double norm2() const { return x[0] * x[0] + x[1] * x[1] + x[2] * x[2]; }
};

// Physical vectors of one array (v or w), about their mean when `centred`.
std::vector<Vec> physical(const std::vector<double>& a, std::size_t N, double scale, bool centred) {
  double m[3] = {0, 0, 0};
  if (centred) {
    for (std::size_t i = 0; i < N; ++i)
      for (int d = 0; d < 3; ++d) m[d] += a[3 * i + d] / scale;
    for (double& x : m) x /= static_cast<double>(N);
  }
  std::vector<Vec> c(N);
  for (std::size_t i = 0; i < N; ++i)
    for (int d = 0; d < 3; ++d) c[i].x[d] = a[3 * i + d] / scale - m[d];
  return c;
}

double component_kurtosis(const std::vector<Vec>& c) {
  double k = 0;
  for (int d = 0; d < 3; ++d) {
    double m2 = 0, m4 = 0;
    for (const Vec& u : c) {
      const double x2 = u.x[d] * u.x[d];
      m2 += x2;
      m4 += x2 * x2;
    }
    const double n = static_cast<double>(c.size());
    k += (m4 / n) / ((m2 / n) * (m2 / n)) / 3.0;
  }
  return k;
}

VelocityStatistics velocity_statistics(const std::vector<Vec>& c, const std::vector<Vec>& s) {
  const double n = static_cast<double>(c.size());
  double c2 = 0, c4 = 0, s2 = 0, s4 = 0, c2s2 = 0, p2 = 0;
  std::size_t aligned = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double a = c[i].norm2(), b = s[i].norm2();
    c2 += a;
    c4 += a * a;
    s2 += b;
    s4 += b * b;
    c2s2 += a * b;
    if (a > 0 && b > 0) {
      const double dot = c[i].x[0] * s[i].x[0] + c[i].x[1] * s[i].x[1] + c[i].x[2] * s[i].x[2];
      p2 += 1.5 * dot * dot / (a * b) - 0.5;
      ++aligned;
    }
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  VelocityStatistics v;
  v.v_kurtosis = component_kurtosis(c);
  v.a20 = 0.6 * (c4 / n) / ((c2 / n) * (c2 / n)) - 1.0;
  const bool spin = s2 > 0;  // smooth spheres keep zero spin: the spin statistics are undefined, not zero
  v.w_kurtosis = spin ? component_kurtosis(s) : nan;
  v.a02 = spin ? 0.6 * (s4 / n) / ((s2 / n) * (s2 / n)) - 1.0 : nan;
  v.a11 = spin ? (c2s2 / n) / ((c2 / n) * (s2 / n)) - 1.0 : nan;
  v.p2_alignment = aligned > 0 ? p2 / static_cast<double>(aligned) : nan;
  return v;
}

// sup |F_n - F| of a sorted sample.
template <class Cdf>
double ks_distance(const std::vector<double>& sorted, Cdf&& F) {
  const double n = static_cast<double>(sorted.size());
  double d = 0;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    const double f = F(sorted[i]);
    d = std::max({d, f - static_cast<double>(i) / n, static_cast<double>(i + 1) / n - f});
  }
  return d;
}

double median_of(std::vector<double> x) {
  const std::size_t h = x.size() / 2;
  std::nth_element(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(h), x.end());
  const double hi = x[h];
  if (x.size() % 2 == 1) return hi;
  return 0.5 * (hi + *std::max_element(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(h)));
}

// Median of the Maxwell (chi, 3 degrees of freedom) law of unit scale: P(3/2, m^2/2) = 1/2.
double maxwell_unit_median() { return std::sqrt(2.0 * boost::math::gamma_p_inv(1.5, 0.5)); }

std::optional<SpinDistribution> spin_distribution(const std::vector<Vec>& s) {
  std::vector<double> mag(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) mag[i] = std::sqrt(s[i].norm2());
  SpinDistribution d;
  d.median = median_of(mag);
  std::vector<double> logs;
  for (double m : mag)
    if (m > 0) logs.push_back(std::log(m));
  if (logs.size() < 2 || !(d.median > 0)) return std::nullopt;
  d.n = logs.size();
  const double n = static_cast<double>(d.n);
  d.lognormal_mu = std::accumulate(logs.begin(), logs.end(), 0.0) / n;
  double var = 0;
  for (double x : logs) var += (x - d.lognormal_mu) * (x - d.lognormal_mu);
  d.lognormal_sigma = std::sqrt(var / n);
  std::sort(logs.begin(), logs.end());
  d.lognormal_ks = ks_distance(logs, [&](double x) {
    return 0.5 * boost::math::erfc(-(x - d.lognormal_mu) / (d.lognormal_sigma * std::numbers::sqrt2));
  });
  d.lognormal_ks_critical = ks_critical_normal_estimated(d.n);
  // The Maxwellian of the same median: its scale a satisfies a * maxwell_unit_median() = median |s|.
  const double a = d.median / maxwell_unit_median();
  d.maxwellian_ks = ks_distance(logs, [&](double x) {
    const double r = std::exp(x) / a;
    return boost::math::gamma_p(1.5, 0.5 * r * r);
  });
  d.maxwellian_ks_critical = ks_critical_specified(d.n);
  double total = 0, fast = 0;
  for (double m : mag) {
    total += m * m;
    if (m > fast_spinner_factor * d.median) {
      fast += m * m;
      ++d.fast_spinner_count;
    }
  }
  d.fast_spinner_share = fast / total;
  return d;
}

std::vector<std::uint64_t> top_spinners(const sim::Snapshot& snap, const std::vector<Vec>& s) {
  const std::size_t N = s.size();
  const std::size_t top = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(top_spinner_fraction * N)));
  std::vector<std::size_t> order(N);
  std::iota(order.begin(), order.end(), 0);
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(top), order.end(),
                    [&](std::size_t i, std::size_t j) { return s[i].norm2() > s[j].norm2(); });
  std::vector<std::uint64_t> ids;
  for (std::size_t k = 0; k < top; ++k) ids.push_back(snap.id.empty() ? order[k] : snap.id[order[k]]);
  return ids;
}

SpatialStatistics spatial_statistics(const sim::Snapshot& snap, const std::vector<Vec>& c, int n) {
  const std::size_t N = c.size();
  const double L = snap.box_length, dN = static_cast<double>(N);
  const std::size_t cells = static_cast<std::size_t>(n) * n * n;
  std::vector<double> count(cells, 0.0);
  std::vector<Vec> sum(cells, Vec{{0, 0, 0}});
  double total = 0;  // sum |c|^2
  for (std::size_t i = 0; i < N; ++i) {
    std::size_t cell = 0;
    for (int d = 2; d >= 0; --d) {
      const int k = std::clamp(static_cast<int>(std::floor(snap.r[3 * i + d] / L * n)), 0, n - 1);
      cell = cell * static_cast<std::size_t>(n) + static_cast<std::size_t>(k);
    }
    count[cell] += 1;
    for (int d = 0; d < 3; ++d) sum[cell].x[d] += c[i].x[d];
    total += c[i].norm2();
  }
  // Between-cell sum of squares B = sum_c |sum_i c_i|^2 / N_c over the M occupied cells.
  double between = 0, occupied = 0, dev = 0;
  const double mean_count = dN / static_cast<double>(cells);
  for (std::size_t k = 0; k < cells; ++k) {
    dev += (count[k] - mean_count) * (count[k] - mean_count);
    if (count[k] == 0) continue;
    occupied += 1;
    between += sum[k].norm2() / count[k];
  }
  SpatialStatistics sp;
  sp.grid = n;
  // Independent velocities of variance T: B/(B + W) ~ Beta(3(M-1)/2, 3(N-M)/2), of mean (M-1)/(N-1).
  const double a = 1.5 * (occupied - 1), b = 1.5 * (dN - occupied);
  sp.flow_energy_fraction = between / total - (occupied - 1) / (dN - 1);
  sp.flow_energy_fraction_noise = std::sqrt(a * b / ((a + b) * (a + b) * (a + b + 1)));
  sp.local_temperature_ratio = ((total - between) / (dN - occupied)) / (total / (dN - 1));
  const double cells_d = static_cast<double>(cells);
  sp.cell_density_variance = (dev / cells_d) / (mean_count * (1.0 - 1.0 / cells_d));
  // Velocity modes J(k) = sum_i c_i exp(-i k.r_i) and density modes at k = 2 pi/L e_d, d = x, y, z.
  const double T = total / (3.0 * (dN - 1));
  double S = 0, JL = 0, JT = 0;
  for (int d = 0; d < 3; ++d) {
    std::complex<double> rho = 0, J[3] = {0, 0, 0};
    for (std::size_t i = 0; i < N; ++i) {
      const double phase = -2.0 * std::numbers::pi * snap.r[3 * i + d] / L;
      const std::complex<double> e(std::cos(phase), std::sin(phase));
      rho += e;
      for (int e3 = 0; e3 < 3; ++e3) J[e3] += c[i].x[e3] * e;
    }
    S += std::norm(rho) / dN / 3.0;
    for (int e3 = 0; e3 < 3; ++e3) (e3 == d ? JL : JT) += std::norm(J[e3]) / 3.0;
  }
  sp.S_kmin = S;
  sp.longitudinal_mode_energy = JL / (dN * T);
  sp.transverse_mode_energy = JT / (2.0 * dN * T);
  if (!(sp.flow_energy_fraction < homogeneous_max_flow_fraction)) sp.inhomogeneous_by.push_back("flow_energy_fraction");
  if (!(sp.cell_density_variance < homogeneous_max_density_variance))
    sp.inhomogeneous_by.push_back("cell_density_variance");
  if (!(sp.S_kmin < homogeneous_max_S_kmin)) sp.inhomogeneous_by.push_back("S_kmin");
  sp.homogeneous = sp.inhomogeneous_by.empty();
  return sp;
}

// "key: value" lines of a provenance text.
std::map<std::string, std::string> provenance_fields(const std::string& text) {
  std::map<std::string, std::string> f;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(pos, end - pos);
    const std::size_t colon = line.find(": ");
    if (colon != std::string::npos) f.emplace(line.substr(0, colon), line.substr(colon + 2));
    pos = end + 1;
  }
  return f;
}

// What must agree for a mean over snapshots to mean anything (seed, stream, tau and tau_max may differ).
constexpr const char* identity_fields[] = {"model", "method", "eps", "mu", "beta0", "beta_min", "q",
                                           "cohesion_kappa", "N", "phi", "tc", "R0"};

void check_match(const sim::Snapshot& a, const std::string& fa, const sim::Snapshot& b, const std::string& fb) {
  const auto bad = [&](const std::string& what) {
    return InputError(fmt::format("snapshot '{}' does not match '{}': {}", fb, fa, what));
  };
  if (a.N != b.N) throw bad(fmt::format("N = {} against {}", b.N, a.N));
  if (a.q != b.q) throw bad(fmt::format("q = {} against {}", b.q, a.q));
  if (a.r.empty() != b.r.empty()) throw bad(b.r.empty() ? "it holds no positions" : "it holds positions");
  if (!a.r.empty() && a.box_length != b.box_length)
    throw bad(fmt::format("box_length = {} against {}", b.box_length, a.box_length));
  const auto pa = provenance_fields(a.provenance), pb = provenance_fields(b.provenance);
  for (const char* key : identity_fields) {
    const auto ia = pa.find(key), ib = pb.find(key);
    if (ia != pa.end() && ib != pb.end() && ia->second != ib->second)
      throw bad(fmt::format("{} = {} against {}", key, ib->second, ia->second));
  }
}

// Snapshots of one run share seed, stream and provenance; they are compared in the order of tau.
Persistence persistence(const std::vector<sim::Snapshot>& snaps, const std::vector<SnapshotAnalysis>& an) {
  std::map<std::tuple<std::uint64_t, std::uint64_t, std::string>, std::vector<std::size_t>> runs;
  for (std::size_t k = 0; k < snaps.size(); ++k)
    runs[{snaps[k].seed, snaps[k].stream, snaps[k].provenance}].push_back(k);
  Persistence p;
  p.top = an.front().top_spinners.size();
  p.chance = static_cast<double>(p.top) / static_cast<double>(an.front().N);
  std::vector<double> shares;
  for (auto& [key, members] : runs) {
    std::stable_sort(members.begin(), members.end(), [&](std::size_t i, std::size_t j) { return an[i].tau < an[j].tau; });
    for (std::size_t m = 1; m < members.size(); ++m) {
      const auto& before = an[members[m - 1]].top_spinners;
      const auto& after = an[members[m]].top_spinners;
      if (an[members[m]].tau == an[members[m - 1]].tau) continue;  // the same state twice
      std::size_t kept = 0;
      for (const auto id : before) kept += std::count(after.begin(), after.end(), id) > 0 ? 1 : 0;
      shares.push_back(static_cast<double>(kept) / static_cast<double>(before.size()));
    }
  }
  p.pairs = shares.size();
  if (p.pairs == 0) return p;
  p.mean = std::accumulate(shares.begin(), shares.end(), 0.0) / static_cast<double>(p.pairs);
  double var = 0;
  for (double x : shares) var += (x - p.mean) * (x - p.mean);
  p.se = p.pairs > 1 ? std::sqrt(var / static_cast<double>(p.pairs - 1) / static_cast<double>(p.pairs)) : 0.0;
  return p;
}

// A number for JSON: finite values as they are, anything else null (an undefined quantity is not a number).
Json number(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

// Adds name (the mean over the values) and, with several values, name_se (their standard error).
void put_mean(Json& j, const std::string& name, const std::vector<double>& x) {
  const double n = static_cast<double>(x.size());
  const double m = std::accumulate(x.begin(), x.end(), 0.0) / n;
  j[name] = number(m);
  if (x.size() < 2) return;
  double var = 0;
  for (double v : x) var += (v - m) * (v - m);
  j[name + "_se"] = number(std::sqrt(var / (n - 1) / n));
}

// "consistent" if every snapshot passes its test, "rejected" if none does, "mixed" otherwise.
std::string verdict(std::size_t passed, std::size_t of) {
  return passed == of ? "consistent" : (passed == 0 ? "rejected" : fmt::format("mixed ({} of {} consistent)", passed, of));
}

}  // namespace

double ks_critical_specified(std::size_t n) {
  const double r = std::sqrt(static_cast<double>(n));
  return 1.358 / (r + 0.12 + 0.11 / r);
}

double ks_critical_normal_estimated(std::size_t n) {
  const double r = std::sqrt(static_cast<double>(n));
  return 0.895 / (r - 0.01 + 0.85 / r);
}

double structure_factor(std::span<const double> r, double L, std::array<int, 3> k) {
  std::complex<double> rho = 0;
  const std::size_t N = r.size() / 3;
  for (std::size_t i = 0; i < N; ++i) {
    double phase = 0;
    for (int d = 0; d < 3; ++d) phase -= 2.0 * std::numbers::pi * k[static_cast<std::size_t>(d)] * r[3 * i + d] / L;
    rho += std::complex<double>(std::cos(phase), std::sin(phase));
  }
  return std::norm(rho) / static_cast<double>(N);
}

SnapshotPackingFraction packing_fraction_of(const sim::Snapshot& s) {
  if (!s.r.empty()) return {s.phi, "the snapshot's (it holds positions)"};
  const auto f = provenance_fields(s.provenance);
  const auto command = f.find("command");
  if (command != f.end() && command->second == "dsmc")
    return {std::nullopt, "not applicable: DSMC has no positions (a homogeneous gas)"};
  const auto phi = f.find("phi");
  if (phi != f.end()) {
    try {
      std::size_t used = 0;
      const double x = std::stod(phi->second, &used);
      if (used == phi->second.size() && std::isfinite(x) && x > 0)
        return {x, "recorded in the snapshot's provenance (the snapshot holds no positions)"};
    } catch (const std::exception&) {
      // not a number: not recorded
    }
  }
  return {std::nullopt, "not recorded: the snapshot holds no positions and its provenance no packing fraction"};
}

void validate(const AnalyzeOptions& o) {
  if (!(o.grid >= min_analyze_grid && o.grid <= max_analyze_grid))
    throw InvalidParameter("grid", fmt::format("an integer in [{}, {}]", min_analyze_grid, max_analyze_grid), o.grid);
}

SnapshotAnalysis analyze_snapshot(const sim::Snapshot& s, const AnalyzeOptions& o, const std::string& file) {
  validate(o);
  if (s.N < 2 || s.v.size() != 3 * s.N || s.w.size() != 3 * s.N)
    throw InputError(fmt::format("snapshot '{}' holds fewer than 2 spheres or arrays of the wrong size", file));
  SnapshotAnalysis a;
  a.file = file;
  a.tau = s.tau;
  a.N = s.N;
  // Velocities about the mean (momentum is conserved: the mean is the frame of the gas); spins as they are: the
  // total spin is not conserved and there is no spin "flow" to remove, while a mean taken over a tail of fast
  // spinners would shift every slow sphere's |omega|.
  const std::vector<Vec> c = physical(s.v, s.N, s.scale, true), w = physical(s.w, s.N, s.scale, false);
  a.velocity = velocity_statistics(c, w);
  a.spin = spin_distribution(w);
  a.top_spinners = top_spinners(s, w);
  if (!s.r.empty()) a.spatial = spatial_statistics(s, c, o.grid);
  return a;
}

Analysis analyze_snapshots(const std::vector<sim::Snapshot>& snaps, const std::vector<std::string>& files,
                           const AnalyzeOptions& o) {
  if (snaps.empty()) throw InvalidParameter("snapshots", "at least one file", 0);
  for (std::size_t k = 1; k < snaps.size(); ++k) check_match(snaps[0], files[0], snaps[k], files[k]);
  // A copy given twice would count as a second sample: a mean with a standard error of 0 that measures nothing.
  for (std::size_t k = 0; k < snaps.size(); ++k)
    for (std::size_t j = k + 1; j < snaps.size(); ++j)
      if (snaps[k].tau == snaps[j].tau && snaps[k].v == snaps[j].v && snaps[k].w == snaps[j].w)
        throw InputError(fmt::format("snapshots '{}' and '{}' hold the same state: give each snapshot once",
                                     files[k], files[j]));
  Analysis an;
  an.grid = o.grid;
  for (std::size_t k = 0; k < snaps.size(); ++k) an.snapshots.push_back(analyze_snapshot(snaps[k], o, files[k]));
  an.persistence = persistence(snaps, an.snapshots);
  return an;
}

Json analysis_json(const Analysis& a) {
  const auto& s = a.snapshots;
  const auto collect = [&](auto&& get) {
    std::vector<double> x;
    for (const auto& one : s) x.push_back(get(one));
    return x;
  };
  Json j;
  Json files = Json::array();
  for (const auto& one : s) files.push_back({{"file", one.file}, {"tau", one.tau}});
  j["snapshots"] = files;
  j["N"] = s.front().N;
  Json v;
  put_mean(v, "v_kurtosis", collect([](const SnapshotAnalysis& x) { return x.velocity.v_kurtosis; }));
  put_mean(v, "w_kurtosis", collect([](const SnapshotAnalysis& x) { return x.velocity.w_kurtosis; }));
  put_mean(v, "a20", collect([](const SnapshotAnalysis& x) { return x.velocity.a20; }));
  put_mean(v, "a02", collect([](const SnapshotAnalysis& x) { return x.velocity.a02; }));
  put_mean(v, "a11", collect([](const SnapshotAnalysis& x) { return x.velocity.a11; }));
  put_mean(v, "p2_alignment", collect([](const SnapshotAnalysis& x) { return x.velocity.p2_alignment; }));
  j["velocity"] = v;
  const bool spin = std::all_of(s.begin(), s.end(), [](const SnapshotAnalysis& x) { return x.spin.has_value(); });
  if (!spin) {
    j["spin"] = "not applicable: at least one snapshot has (almost) no spin (the median |omega| about the mean is 0)";
  } else {
    Json w;
    const auto sp = [&](auto&& get) { return collect([&](const SnapshotAnalysis& x) { return get(*x.spin); }); };
    put_mean(w, "lognormal_mu", sp([](const SpinDistribution& d) { return d.lognormal_mu; }));
    put_mean(w, "lognormal_sigma", sp([](const SpinDistribution& d) { return d.lognormal_sigma; }));
    put_mean(w, "lognormal_ks", sp([](const SpinDistribution& d) { return d.lognormal_ks; }));
    put_mean(w, "lognormal_ks_critical", sp([](const SpinDistribution& d) { return d.lognormal_ks_critical; }));
    std::size_t ln_ok = 0, mx_ok = 0;
    for (const auto& x : s) {
      ln_ok += x.spin->lognormal_consistent() ? 1 : 0;
      mx_ok += x.spin->maxwellian_consistent() ? 1 : 0;
    }
    w["lognormal_verdict"] = verdict(ln_ok, s.size());
    put_mean(w, "median_abs_omega", sp([](const SpinDistribution& d) { return d.median; }));
    put_mean(w, "maxwellian_ks", sp([](const SpinDistribution& d) { return d.maxwellian_ks; }));
    put_mean(w, "maxwellian_ks_critical", sp([](const SpinDistribution& d) { return d.maxwellian_ks_critical; }));
    w["maxwellian_verdict"] = verdict(mx_ok, s.size());
    w["fast_spinner_threshold"] = fmt::format("|omega| > {:g} x median |omega|", fast_spinner_factor);
    put_mean(w, "fast_spinner_share", sp([](const SpinDistribution& d) { return d.fast_spinner_share; }));
    if (s.size() == 1)
      w["fast_spinner_count"] = s.front().spin->fast_spinner_count;  // a count, not a mean
    else
      put_mean(w, "fast_spinner_count",
               sp([](const SpinDistribution& d) { return static_cast<double>(d.fast_spinner_count); }));
    j["spin"] = w;
  }
  const Persistence& p = a.persistence;
  if (p.pairs == 0) {
    j["persistence"] = "not applicable: no two snapshots of one run at different tau";
  } else {
    Json x = {{"top_spinners", p.top}, {"pairs", p.pairs}, {"top_spinner_persistence", p.mean}};
    if (p.pairs > 1) x["top_spinner_persistence_se"] = p.se;
    x["chance"] = p.chance;
    j["persistence"] = x;
  }
  const bool spatial = s.front().spatial.has_value();
  if (!spatial) {
    j["spatial"] = "not applicable: the snapshots hold no positions (DSMC, or a binary snapshot)";
  } else {
    Json x;
    x["grid"] = a.grid;
    const auto sp = [&](auto&& get) { return collect([&](const SnapshotAnalysis& y) { return get(*y.spatial); }); };
    put_mean(x, "flow_energy_fraction", sp([](const SpatialStatistics& d) { return d.flow_energy_fraction; }));
    put_mean(x, "flow_energy_fraction_noise", sp([](const SpatialStatistics& d) { return d.flow_energy_fraction_noise; }));
    put_mean(x, "transverse_mode_energy", sp([](const SpatialStatistics& d) { return d.transverse_mode_energy; }));
    put_mean(x, "longitudinal_mode_energy", sp([](const SpatialStatistics& d) { return d.longitudinal_mode_energy; }));
    put_mean(x, "S_kmin", sp([](const SpatialStatistics& d) { return d.S_kmin; }));
    put_mean(x, "cell_density_variance", sp([](const SpatialStatistics& d) { return d.cell_density_variance; }));
    put_mean(x, "local_temperature_ratio", sp([](const SpatialStatistics& d) { return d.local_temperature_ratio; }));
    std::size_t homogeneous = 0;
    Json by = Json::array();
    for (const auto& y : s) {
      homogeneous += y.spatial->homogeneous ? 1 : 0;
      for (const auto& name : y.spatial->inhomogeneous_by)
        if (std::find(by.begin(), by.end(), Json(name)) == by.end()) by.push_back(name);
    }
    x["homogeneous"] = homogeneous == s.size();
    if (s.size() > 1) x["homogeneous_snapshots"] = homogeneous;
    x["inhomogeneous_by"] = by;
    j["spatial"] = x;
  }
  return j;
}

}  // namespace roughcool::compare
