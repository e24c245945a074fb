#include "roughcool/compare/sweep.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "roughcool/compare/diagnostics.hpp"
#include "roughcool/compare/run_cost.hpp"
#include "roughcool/sim/dsmc.hpp"
#include "roughcool/sim/run.hpp"
#include "roughcool/sim/simulation.hpp"
#include "roughcool/sim/snapshot.hpp"
#include "roughcool/theory/asymptotic.hpp"
#include "roughcool/theory/error.hpp"
#include "roughcool/theory/output_file.hpp"
#include "roughcool/theory/phase_boundary.hpp"
#include "roughcool/theory/tagged_spinner.hpp"

namespace roughcool::compare {
namespace fs = std::filesystem;

namespace {

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return std::string(s.substr(b, e - b + 1));
}

std::vector<std::string> split(std::string_view s, char d) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const auto at = s.find(d, start);
    out.push_back(trim(s.substr(start, at == std::string_view::npos ? std::string_view::npos : at - start)));
    if (at == std::string_view::npos) return out;
    start = at + 1;
  }
}

// A number the whole of `text` spells ("inf" included); false for anything else.
bool parse_number(const std::string& text, double& x) {
  if (text.empty()) return false;
  char* end = nullptr;
  x = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && !std::isnan(x);
}

double& field(Material& m, const std::string& parameter) {
  if (parameter == "eps") return m.eps;
  if (parameter == "mu") return m.mu;
  if (parameter == "beta0") return m.beta0;
  if (parameter == "q") return m.q;
  return m.beta_min;
}

bool is_parameter(const std::string& p) {
  return p == "eps" || p == "mu" || p == "beta0" || p == "q" || p == "beta_min";
}

// The floor is beta_min in the files' columns and --beta-min on the command line: both spellings name it.
std::string canonical_parameter(std::string p) { return p == "beta-min" ? "beta_min" : p; }

// "x" as it round-trips; non-finite values are written so that strtod reads them back.
std::string num(double x) { return fmt::format("{}", x); }

}  // namespace

std::vector<SweepPoint> parse_materials(std::string_view text, const std::string& source) {
  std::vector<SweepPoint> points;
  std::vector<std::string> columns;
  std::set<std::string> names;
  std::size_t line_no = 0, start = 0;
  while (start <= text.size()) {
    const auto nl = text.find('\n', start);
    const std::string line = trim(text.substr(start, nl == std::string_view::npos ? std::string_view::npos : nl - start));
    start = nl == std::string_view::npos ? text.size() + 1 : nl + 1;
    ++line_no;
    if (line.empty() || line.front() == '#') continue;
    const auto cells = split(line, ',');
    const auto at = [&](const std::string& column) { return fmt::format("{}: line {}, column {}", source, line_no, column); };
    if (columns.empty()) {
      for (const auto& cell : cells) {
        const std::string c = canonical_parameter(cell);
        if (c != "name" && !is_parameter(c))
          throw InputError(fmt::format("{}: unknown column '{}': allowed name, eps, mu, beta0, q, beta_min (or beta-min)",
                                       at(std::to_string(columns.size() + 1)), c));
        if (std::find(columns.begin(), columns.end(), c) != columns.end())
          throw InputError(fmt::format("{}: the column '{}' is repeated", at(std::to_string(columns.size() + 1)), c));
        columns.push_back(c);
      }
      for (const char* required : {"name", "eps", "mu", "beta0"})
        if (std::find(columns.begin(), columns.end(), required) == columns.end())
          throw InputError(fmt::format("{}: line {}: the header has no column '{}' (required: name, eps, mu, beta0; "
                                       "optional: q, beta_min)", source, line_no, required));
      continue;
    }
    if (cells.size() != columns.size())
      throw InputError(fmt::format("{}: line {}: {} fields, the header has {}", source, line_no, cells.size(),
                                   columns.size()));
    SweepPoint p;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (cells[i].empty()) throw InputError(at(columns[i]) + ": the cell is empty");
      if (columns[i] == "name") {
        if (!names.insert(cells[i]).second)
          throw InputError(fmt::format("{}: the name '{}' is used twice", at("name"), cells[i]));
        p.name = cells[i];
        continue;
      }
      double x = 0;
      if (!parse_number(cells[i], x)) throw InputError(fmt::format("{}: '{}' is not a number", at(columns[i]), cells[i]));
      field(p.material, columns[i]) = x;
    }
    try {
      validate(p.material);
    } catch (const InvalidParameter& e) {
      throw InputError(fmt::format("{}: {}", at(e.name()), e.what()));
    }
    points.push_back(std::move(p));
    if (points.size() > max_sweep_points)
      throw InputError(fmt::format("{}: more than {} materials", source, max_sweep_points));
  }
  if (columns.empty()) throw InputError(source + ": no header line (name,eps,mu,beta0[,q,beta_min])");
  if (points.empty()) throw InputError(source + ": no materials below the header");
  return points;
}

std::vector<SweepPoint> read_materials(const std::string& path) {
  // Checked before opening: a FIFO would block the open, and a device such as /dev/zero has no end.
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(fmt::format("cannot read the materials file '{}': it is a directory", path));
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw InputError(fmt::format("cannot read the materials file '{}': it is not a regular file (a device, FIFO or "
                                 "socket)", path));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("cannot read the materials file '{}': {}", path, std::strerror(errno)));
  std::ostringstream s;
  s << in.rdbuf();
  return parse_materials(s.str(), path);
}

GridError::GridError(std::string axis, std::string reason)
    : InputError(axis.empty() ? fmt::format("grid: {}", reason) : fmt::format("grid axis '{}': {}", axis, reason)),
      axis_(std::move(axis)),
      reason_(std::move(reason)) {}

GridAxis parse_grid_axis(const std::string& text) {
  const auto bad = [&](const std::string& what) {
    return GridError(text, fmt::format("{}; expected PARAMETER=LO:HI:N or PARAMETER=V1,V2,... with PARAMETER one "
                                       "of eps, mu, beta0, q, beta_min (or beta-min)", what));
  };
  const auto eq = text.find('=');
  if (eq == std::string::npos) throw bad("no '='");
  GridAxis a;
  a.text = text;
  a.parameter = canonical_parameter(trim(text.substr(0, eq)));
  if (!is_parameter(a.parameter)) throw bad(fmt::format("unknown parameter '{}'", a.parameter));
  const std::string spec = text.substr(eq + 1);
  if (spec.find(':') != std::string::npos) {
    const auto f = split(spec, ':');
    if (f.size() != 3) throw bad(fmt::format("a range has 3 fields LO:HI:N, got {}", f.size()));
    double lo = 0, hi = 0, n = 0;
    if (!parse_number(f[0], lo) || !std::isfinite(lo)) throw bad(fmt::format("field LO = '{}' is not a finite number", f[0]));
    if (!parse_number(f[1], hi) || !std::isfinite(hi)) throw bad(fmt::format("field HI = '{}' is not a finite number", f[1]));
    if (!parse_number(f[2], n) || n != std::floor(n) || n < 1 || n > static_cast<double>(max_sweep_points))
      throw bad(fmt::format("field N = '{}' is not an integer in [1, {}]", f[2], max_sweep_points));
    if (n == 1 && lo != hi) throw bad("field N = 1 needs LO = HI");
    if (n > 1 && !(hi > lo)) throw bad(fmt::format("field HI = '{}' is not above LO", f[1]));
    const auto count = static_cast<std::size_t>(n);
    for (std::size_t i = 0; i < count; ++i)
      a.values.push_back(i + 1 == count ? hi : lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(count - 1));
  } else {
    const auto f = split(spec, ',');
    for (std::size_t i = 0; i < f.size(); ++i) {
      double x = 0;
      if (!parse_number(f[i], x)) throw bad(fmt::format("value {} = '{}' is not a number", i + 1, f[i]));
      a.values.push_back(x);
    }
  }
  return a;
}

std::vector<SweepPoint> grid_points(const std::vector<GridAxis>& axes, const Material& base) {
  if (axes.empty()) throw GridError("", "no axis given");
  std::size_t total = 1;
  for (std::size_t i = 0; i < axes.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j)
      if (axes[j].parameter == axes[i].parameter)
        throw GridError(axes[i].text, fmt::format("the parameter {} has an axis already", axes[i].parameter));
    total *= axes[i].values.size();
    if (total > max_sweep_points) throw GridError("", fmt::format("more than {} points", max_sweep_points));
  }
  // Each value checked on its own axis first, so that the message names the axis that holds it.
  for (const auto& a : axes)
    for (double x : a.values) {
      Material m = base;
      field(m, a.parameter) = x;
      if (a.parameter == "beta0" && m.beta_min > m.beta0) m.beta_min = -1;
      if (a.parameter == "beta_min" && m.beta0 < x) m.beta0 = 1;
      try {
        validate(m);
      } catch (const InvalidParameter& e) {
        throw GridError(a.text, e.what());
      }
    }
  std::vector<SweepPoint> points;
  std::vector<std::size_t> idx(axes.size(), 0);
  for (std::size_t k = 0; k < total; ++k) {
    SweepPoint p{"", base};
    for (std::size_t i = 0; i < axes.size(); ++i) {
      field(p.material, axes[i].parameter) = axes[i].values[idx[i]];
      p.name += fmt::format("{}{}={:.6g}", i ? " " : "", axes[i].parameter, axes[i].values[idx[i]]);
    }
    try {
      validate(p.material);
    } catch (const InvalidParameter& e) {
      throw GridError("", fmt::format("point '{}': {}", p.name, e.what()));
    }
    points.push_back(std::move(p));
    for (std::size_t i = axes.size(); i-- > 0;) {  // the last axis varies fastest
      if (++idx[i] < axes[i].values.size()) break;
      idx[i] = 0;
    }
  }
  return points;
}

// ---------------------------------------------------------------------------------------------------------------

namespace {

using Values = std::map<std::string, std::string>;

const char* const late_quantities[] = {"T", "R", "R_over_T", "R_over_T_growth", "spin_kurtosis", "spin_top1_share",
                                       "velocity_kurtosis", "collisions_per_particle"};

// The theory of one material: phase, fold, zeros. Cells in the order of theory_columns.
const std::vector<std::string> theory_columns = {"phase", "mu1", "mu2", "x_fold", "k1", "stability1", "k2",
                                                 "stability2", "critical_ratio"};

Values theory_of(const Material& m) {
  Values v;
  const FoldPoint f = mu1_fold(m.eps, m.beta0, m.q);
  v["mu1"] = num(f.mu1);
  v["mu2"] = num(f.mu2);
  v["x_fold"] = num(f.x_fold);
  if (m.beta_min > -1) {
    v["phase"] = "haff (floor)";  // Sec. 4: the floor keeps R/T bounded; Eq. (23) does not apply
    return v;
  }
  const AsymptoticState st = asymptotic_state(m);
  v["phase"] = std::string(enum_name(st.phase));
  for (std::size_t i = 0; i < st.zeros.size() && i < 2; ++i) {
    v[fmt::format("k{}", i + 1)] = num(st.zeros[i].k);
    v[fmt::format("stability{}", i + 1)] = std::string(enum_name(st.zeros[i].stability));
  }
  if (st.critical_ratio) v["critical_ratio"] = num(*st.critical_ratio);
  return v;
}

// The tagged-spinner theory of one material (docs/tail.md) for samples of N spheres: escapes yes/no/undefined,
// the threshold (bulk rms spins), the share of the Maxwellian above it and the crossover times (infinite sample
// and a typical sample of N). Keys as the tail_columns.
const std::vector<std::string> tail_columns = {"tail_escapes", "tail_threshold", "tail_escape_fraction",
                                               "tail_crossover_time", "tail_crossover_time_N"};

Values tail_of(const Material& m, std::size_t N) {
  TailOptions o;
  o.sizes = {static_cast<double>(N)};
  const TailTheory t = tail_theory(m, o);
  Values v;
  v["tail_escapes"] = t.escapes ? (*t.escapes ? "yes" : "no") : "undefined";
  if (t.threshold) {
    v["tail_threshold"] = num(*t.threshold);
    v["tail_escape_fraction"] = num(t.escape_fraction);
  }
  if (t.crossover_tau) v["tail_crossover_time"] = num(*t.crossover_tau);
  if (!t.samples.empty() && t.samples.front().crossover_tau) v["tail_crossover_time_N"] = num(*t.samples.front().crossover_tau);
  return v;
}

// Late-time measurements of one replica: two observations a decade apart and the final spins and velocities.
Values late_values(const sim::Observables& early, const sim::Observables& late, const std::vector<double>& v,
                   const std::vector<double>& w) {
  Values r;
  r["T"] = num(late.T_tr);
  r["R"] = num(late.T_rot);
  r["R_over_T"] = num(late.T_rot / late.T_tr);
  const double growth = late.T_rot == 0 && early.T_rot == 0
                            ? 0.0
                            : std::log10((late.T_rot / late.T_tr) / (early.T_rot / early.T_tr)) /
                                  std::log10(late.tau / early.tau);
  r["R_over_T_growth"] = num(growth);
  const VectorDiagnostics ds = vector_diagnostics(w), dv = vector_diagnostics(v);
  r["spin_kurtosis"] = num(ds.kurtosis_component);
  r["spin_top1_share"] = num(ds.top1_energy_fraction);
  r["velocity_kurtosis"] = num(dv.kurtosis_component);
  r["collisions_per_particle"] = num(late.collisions_per_particle);
  return r;
}

std::vector<double> physical(const std::vector<double>& x, double scale) {
  std::vector<double> out(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) out[i] = x[i] / scale;
  return out;
}

std::string encode(std::size_t task, const Values& v) {
  std::string s = fmt::format("task: {}\n", task);
  for (const auto& [k, x] : v) s += k + "=" + x + "\n";
  return s + "end\n";
}

// The values of a task file, or false if the file is missing or not a complete result of this task.
bool decode(const std::string& path, std::size_t task, Values& v) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::string line;
  if (!std::getline(in, line) || line != fmt::format("task: {}", task)) return false;
  v.clear();
  while (std::getline(in, line)) {
    if (line == "end") return true;
    const auto eq = line.find('=');
    if (eq == std::string::npos) return false;
    v[line.substr(0, eq)] = line.substr(eq + 1);
  }
  return false;
}

std::string value_or_empty(const Values& v, const std::string& key) {
  const auto it = v.find(key);
  return it == v.end() ? std::string() : it->second;
}

double number(const Values& v, const std::string& key) {
  double x = NAN;
  const std::string s = value_or_empty(v, key);
  if (!s.empty()) x = std::strtod(s.c_str(), nullptr);
  return x;
}

// The engines' parameters for one task (point material, stream id) of the sweep.
sim::DsmcParams dsmc_params(const SweepConfig& c, const Material& m, std::uint64_t stream) {
  sim::DsmcParams p;
  p.N = c.N;
  p.material = m;
  p.R0 = c.R0;
  p.epoch = c.epoch;
  p.seed = c.seed;
  p.stream = stream;
  return p;
}

sim::Params sim_params(const SweepConfig& c, const Material& m, std::uint64_t stream) {
  sim::Params p;
  p.N = c.N;
  p.phi = c.phi;
  p.tc = c.tc;
  p.material = m;
  p.seed = c.seed;
  p.stream = stream;
  return p;
}

std::uint32_t points_checksum(const std::vector<SweepPoint>& points) {
  std::string s;
  for (const auto& p : points)
    s += fmt::format("{},{},{},{},{},{}\n", p.name, p.material.eps, p.material.mu, p.material.beta0, p.material.q,
                     p.material.beta_min);
  return sim::detail::crc32(s.data(), s.size());
}

}  // namespace

Sweep::Sweep(SweepConfig config, std::vector<SweepPoint> points) : c_(std::move(config)), points_(std::move(points)) {
  if (points_.empty()) throw InputError("sweep: no points");
  for (const auto& p : points_) validate(p.material);
  if (c_.out_dir.empty()) throw InvalidParameter("out", "a directory name", std::string("''"));
  if (!(std::isfinite(c_.growth_threshold) && c_.growth_threshold > 0 && c_.growth_threshold < 10))
    throw InvalidParameter("growth_threshold", "(0, 10)", c_.growth_threshold);
  if (c_.engine == SweepEngine::theory) {
    if (c_.replicas != 1) throw InvalidParameter("replicas", "1 for the theory engine (it is deterministic)", c_.replicas);
  } else {
    sim::validate_replicas(c_.replicas, 0);
    if (!(c_.tau_max > 0 && c_.tau_max <= 1e12)) throw InvalidParameter("tau_max", "(0, 1e12]", c_.tau_max);
    for (const auto& p : points_)
      sim::check_run_cost(c_.N, cooling_collision_estimate(p.material, c_.engine == SweepEngine::dsmc ? c_.R0 : 0.0),
                          c_.tau_max, c_.replicas);
  }
  if (c_.engine == SweepEngine::dsmc) sim::validate(dsmc_params(c_, points_.front().material, 0));
  if (c_.engine == SweepEngine::sim) sim::validate(sim_params(c_, points_.front().material, 0));
  if (c_.plot) {
    for (const auto& p : points_)
      if (p.material.beta0 != points_.front().material.beta0 || p.material.q != points_.front().material.q)
        throw InputError("the points have different beta0 or q, and the phase-diagram plot is drawn at one beta0 and q");
  }
}

Provenance Sweep::provenance() const {
  Provenance p = Provenance::for_command("sweep");
  p.set("engine", std::string(enum_name(c_.engine))).set("points", points_.size())
      .set("points_crc32", points_checksum(points_));
  if (c_.engine == SweepEngine::theory) {
    p.set("model", "HCS Eqs. (18), (23)-(27) of Herbst, Huthmann & Zippelius (2000)")
        .set("method", "zeros of Eq. (23) and their stability (docs/phase.md); mu1: fold of Eq. (23), Newton; "
                       "mu2: Eq. (27)")
        .set("seed", nullptr);
    return p;
  }
  p.set("replicas", c_.replicas).set("seed", c_.seed)
      .set("streams", fmt::format("point p, replica r: stream id p * {} + r", stream_stride))
      .set("N", c_.N).set("tau_max", c_.tau_max)
      .set("measured", "T, R at tau_max; R_over_T_growth = d log10(R/T) / d log10(tau) from tau_max/10 to tau_max; "
                       "spin and velocity kurtosis (Gaussian 3) and top-1% spin energy share (Maxwell " +
                           fmt::format("{:.4g}", maxwell_top_energy_fraction(0.01)) + ") at tau_max")
      .set("statistics", "mean over replicas and standard error (sample sd / sqrt(M)); empty with one replica")
      .set("growth_threshold", c_.growth_threshold)
      .set("classification", "simulated: growing if R_over_T_growth > growth_threshold, else bounded; expected: "
                             "theory phase smooth, or intermediate with R(0)/T(0) above critical_ratio -> growing")
      .set("tail_theory", "tagged spinner in the Gaussian HCS bath (docs/tail.md), samples of N spheres; "
                          "tail_expected: expected growing, or tail_crossover_time_N <= tau_max -> growing");
  if (c_.engine == SweepEngine::dsmc)
    p.set("model", sim::dsmc_model).set("method", sim::dsmc_method).set("R0", c_.R0).set("epoch", c_.epoch);
  else
    p.set("model", sim::event_driven_model)
        .set("method", "event-driven molecular dynamics, the paper's protocol (docs/sim.md)")
        .set("phi", c_.phi).set("tc", c_.tc).set("equilibration", sim::Params{}.equilibration)
        .set("R0", 0);
  return p;
}

std::string Sweep::task_file(std::size_t task) const {
  return (fs::path(c_.out_dir) / "tasks" / fmt::format("task_{:07d}.txt", task)).string();
}

std::vector<std::size_t> Sweep::prepare() const {
  const fs::path dir(c_.out_dir);
  const std::string record = provenance().lines();
  const fs::path sweep_file = dir / "sweep.txt";
  std::error_code ec;
  if (fs::exists(sweep_file, ec)) {
    std::ifstream in(sweep_file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    if (s.str() != record) {
      if (!c_.force)
        throw sim::DirectoryInUse(
            fmt::format("output directory '{}' holds a different sweep (its sweep.txt differs): start afresh or "
                        "choose another directory", c_.out_dir),
            false);
      fs::remove_all(dir / "tasks", ec);
      fs::remove(dir / "results.csv", ec);
    }
  } else if (c_.force) {
    fs::remove_all(dir / "tasks", ec);
  }
  create_output_directory((dir / "tasks").string());
  write_file_atomically(sweep_file.string(), record);
  std::vector<std::size_t> pending;
  Values v;
  for (std::size_t t = 0; t < tasks(); ++t)
    if (!decode(task_file(t), t, v)) pending.push_back(t);
  return pending;
}

std::size_t Sweep::done() const {
  std::size_t n = 0;
  Values v;
  for (std::size_t t = 0; t < tasks(); ++t) n += decode(task_file(t), t, v) ? 1 : 0;
  return n;
}

std::string Sweep::compute(std::size_t task) const {
  if (task >= tasks()) throw InvalidParameter("task", fmt::format("[0, {})", tasks()), static_cast<double>(task));
  const SweepPoint& pt = points_[point_of(task)];
  const std::uint64_t stream = point_of(task) * stream_stride + static_cast<std::uint64_t>(replica_of(task));
  const double tau_early = c_.tau_max / 10;
  // The tail theory's prediction for the point, once per point (with its first replica).
  const auto with_tail = [&](Values v) {
    if (replica_of(task) == 0) v.merge(tail_of(pt.material, c_.N));
    return v;
  };
  switch (c_.engine) {
    case SweepEngine::theory:
      return encode(task, theory_of(pt.material));
    case SweepEngine::dsmc: {
      sim::Dsmc d(dsmc_params(c_, pt.material, stream));
      d.run_to_tau(tau_early);
      const sim::Observables early = d.observe();
      d.run_to_tau(c_.tau_max);
      const sim::Observables late = d.observe();
      return encode(task, with_tail(late_values(early, late, physical(d.v(), d.scale()), physical(d.w(), d.scale()))));
    }
    case SweepEngine::sim: {
      sim::Simulation s(sim_params(c_, pt.material, stream));
      s.equilibrate();
      sim::Observables early{}, late{};
      Values r;
      try {
        s.run_to_tau(tau_early);
        early = s.observe();
        s.run_to_tau(c_.tau_max);
        late = s.observe();
        r["collapsed"] = "0";
      } catch (const sim::CollapseDetected&) {
        // The gas has clustered: the homogeneous theory does not apply any more. What was reached is kept.
        late = s.observe();
        if (early.tau == 0) early = late;
        r["collapsed"] = "1";
        r["stopped_at_tau"] = num(late.tau);
      }
      std::vector<double> v, w;
      s.velocities(v, w);
      Values m = late_values(early, late, physical(v, s.scale()), physical(w, s.scale()));
      if (r["collapsed"] == "1") m["R_over_T_growth"] = "nan";
      m.insert(r.begin(), r.end());
      return encode(task, with_tail(std::move(m)));
    }
  }
  return {};
}

void Sweep::record(std::size_t task, const std::string& result) const { write_file_atomically(task_file(task), result); }

namespace {

// mean and standard error of xs; empty cells if any is not finite (or, for the error, with one value).
std::pair<std::string, std::string> mean_se(const std::vector<double>& xs) {
  for (double x : xs)
    if (!std::isfinite(x)) return {"", ""};
  double s = 0;
  for (double x : xs) s += x;
  const double mean = s / static_cast<double>(xs.size());
  if (xs.size() < 2) return {num(mean), ""};
  double ss = 0;
  for (double x : xs) ss += (x - mean) * (x - mean);
  const double se = std::sqrt(ss / static_cast<double>(xs.size() - 1) / static_cast<double>(xs.size()));
  return {num(mean), num(se)};
}

std::string join(const std::vector<std::string>& cells) {
  std::string s;
  for (std::size_t i = 0; i < cells.size(); ++i) s += (i ? "," : "") + cells[i];
  return s + "\n";
}

}  // namespace

void Sweep::finish() const {
  const fs::path dir(c_.out_dir);
  std::vector<std::string> columns = {"name", "eps", "mu", "beta0", "q", "beta_min"};
  const bool theory = c_.engine == SweepEngine::theory;
  if (theory) {
    columns.insert(columns.end(), theory_columns.begin(), theory_columns.end());
  } else {
    columns.push_back("replicas");
    for (const char* q : late_quantities) {
      columns.push_back(q);
      columns.push_back(std::string(q) + "_se");
    }
    if (c_.engine == SweepEngine::sim) columns.push_back("collapsed_replicas");
    for (const char* t : {"theory_phase", "mu1", "mu2", "critical_ratio", "expected", "simulated", "agree"})
      columns.push_back(t);
    columns.insert(columns.end(), tail_columns.begin(), tail_columns.end());
    for (const char* t : {"tail_expected", "tail_agree"}) columns.push_back(t);
  }
  std::string csv = provenance().lines("# ") + join(columns);
  const int M = replicas();
  for (std::size_t p = 0; p < points_.size(); ++p) {
    const Material& m = points_[p].material;
    std::vector<std::string> row = {points_[p].name, num(m.eps), num(m.mu), num(m.beta0), num(m.q), num(m.beta_min)};
    std::vector<Values> reps(static_cast<std::size_t>(M));
    for (int r = 0; r < M; ++r) {
      const std::size_t t = p * static_cast<std::size_t>(M) + static_cast<std::size_t>(r);
      if (!decode(task_file(t), t, reps[static_cast<std::size_t>(r)]))
        throw InputError(fmt::format("sweep: the result of task {} (point '{}', replica {}) is missing in '{}'", t,
                                     points_[p].name, r, task_file(t)));
    }
    if (theory) {
      for (const auto& c : theory_columns) row.push_back(value_or_empty(reps[0], c));
    } else {
      row.push_back(std::to_string(M));
      for (const char* q : late_quantities) {
        std::vector<double> xs;
        for (const auto& v : reps) xs.push_back(number(v, q));
        const auto [mean, se] = mean_se(xs);
        row.push_back(mean);
        row.push_back(se);
      }
      if (c_.engine == SweepEngine::sim) {
        int collapsed = 0;
        for (const auto& v : reps) collapsed += value_or_empty(v, "collapsed") == "1" ? 1 : 0;
        row.push_back(std::to_string(collapsed));
      }
      const Values th = theory_of(m);
      const std::string phase = th.at("phase");
      const double R0 = c_.engine == SweepEngine::dsmc ? c_.R0 : 0.0;
      const double crit = number(th, "critical_ratio");
      const bool expected_growing = phase == "smooth" || (phase == "intermediate" && R0 > crit);
      std::vector<double> growth;
      for (const auto& v : reps) growth.push_back(number(v, "R_over_T_growth"));
      const auto g = mean_se(growth).first;
      const bool no_spin = number(reps[0], "R") == 0;
      std::string simulated = g.empty() ? "" : no_spin ? "none" : std::strtod(g.c_str(), nullptr) > c_.growth_threshold ? "growing" : "bounded";
      const std::string expected = expected_growing ? "growing" : "bounded";
      const auto agree = [&](const std::string& e) {
        return simulated == "growing" || simulated == "bounded" ? (simulated == e ? "yes" : "no") : "";
      };
      row.insert(row.end(), {phase, th.at("mu1"), th.at("mu2"), value_or_empty(th, "critical_ratio"), expected,
                             simulated, agree(expected)});
      // With the tail theory: also growing where the escaped spinners' energy overtakes the bulk's, in a typical
      // sample of N spheres, before tau-max.
      for (const auto& c : tail_columns) row.push_back(value_or_empty(reps[0], c));
      const double tail_tau = number(reps[0], "tail_crossover_time_N");
      const std::string tail_expected = expected_growing || tail_tau <= c_.tau_max ? "growing" : "bounded";
      row.insert(row.end(), {tail_expected, agree(tail_expected)});
    }
    csv += join(row);
  }
  write_file_atomically((dir / "results.csv").string(), csv);
  if (!c_.plot) return;

  // The phase diagram: the points in the (eps, mu) plane by class, and the theory's lines mu1(eps), mu2(eps).
  double lo = 1, hi = 0;
  for (const auto& p : points_) {
    lo = std::min(lo, p.material.eps);
    hi = std::max(hi, p.material.eps);
  }
  if (!(hi > lo)) lo = 0, hi = 1;
  const double beta0 = points_.front().material.beta0, q = points_.front().material.q;
  std::vector<double> eps;
  for (int i = 0; i <= 100; ++i) eps.push_back(i == 100 ? hi : lo + (hi - lo) * i / 100.0);
  std::string lines = provenance().set("content", "phase lines at the sweep's beta0 and q").lines("# ") + "eps,mu1,mu2\n";
  for (const auto& f : phase_line(beta0, eps, q)) lines += fmt::format("{},{},{}\n", f.eps, f.mu1, f.mu2);
  write_file_atomically((dir / "phase_lines.csv").string(), lines);
  const auto col = [&](const std::string& name) {
    return static_cast<int>(std::find(columns.begin(), columns.end(), name) - columns.begin()) + 1;
  };
  const int cls = theory ? col("phase") : col("simulated");
  std::vector<std::pair<std::string, std::string>> classes;
  if (theory)
    classes = {{"rough", "pt 7 lc rgb '#1f77b4'"}, {"intermediate", "pt 9 lc rgb '#2ca02c'"}, {"smooth", "pt 5 lc rgb '#d62728'"}};
  else
    classes = {{"bounded", "pt 7 lc rgb '#1f77b4'"}, {"growing", "pt 5 lc rgb '#d62728'"}};
  std::string plot = fmt::format(
      "plot 'phase_lines.csv' every ::1 using 1:2 with lines lw 2 lc rgb 'black' title 'mu1 (theory)', \\\n"
      "     '' every ::1 using 1:3 with lines lw 2 dt 2 lc rgb 'black' title 'mu2 (theory, Eq. 27)'");
  for (const auto& [name, style] : classes)
    plot += fmt::format(", \\\n     'results.csv' every ::1 using 2:(strcol({}) eq '{}' ? $3 : NaN) with points {} ps 1.2 title '{}'",
                        cls, name, style, theory ? name : "R/T " + name + " (" + std::string(enum_name(c_.engine)) + ")");
  if (!theory) {
    // The tail theory's prediction around each point: a ring where spinners escape (in a sample of N spheres, by
    // tau-max, their energy overtakes the bulk's: a large ring; only eventually or in a larger sample: a small one).
    plot += fmt::format(", \\\n     'results.csv' every ::1 using 2:(strcol({}) eq 'yes' && strcol({}) eq 'bounded' ? $3 : NaN) "
                        "with points pt 6 ps 2.0 lc rgb '#7f7f7f' title 'tail theory: spins escape (not by tau-max in N)'",
                        col("tail_escapes"), col("tail_expected"));
    plot += fmt::format(", \\\n     'results.csv' every ::1 using 2:(strcol({}) eq 'yes' && strcol({}) eq 'growing' ? $3 : NaN) "
                        "with points pt 6 ps 3.0 lw 2 lc rgb '#ff7f0e' title 'tail theory: escaped energy overtakes the "
                        "bulk by tau-max'",
                        col("tail_escapes"), col("tail_expected"));
  }
  const std::string gp = fmt::format(
      "{}set datafile separator ','\nset terminal pngcairo size 800,600 font ',10'\nset output 'phase_diagram.png'\n"
      "set grid\nset offsets graph 0.04, graph 0.04, graph 0.04, 0\nset key outside bottom center horizontal\nset xlabel 'eps'\nset ylabel 'mu'\nset yrange [0:*]\n"
      "set title 'Phase diagram at beta0 = {}, q = {}: {} (points), theory lines'\n{}\n",
      provenance().lines("# "), beta0, q, theory ? "theory phase" : "late-time R/T from " + std::string(enum_name(c_.engine)),
      plot);
  write_file_atomically((dir / "phase_diagram.gp").string(), gp);
  if (std::system("command -v gnuplot >/dev/null 2>&1") == 0) {
    const std::string cmd = fmt::format("cd '{}' && gnuplot phase_diagram.gp 2>gnuplot.log", c_.out_dir);
    if (std::system(cmd.c_str()) != 0)
      throw SolverFailure(fmt::format("gnuplot failed on {}/phase_diagram.gp (see gnuplot.log)", c_.out_dir));
  }
}

}  // namespace roughcool::compare
