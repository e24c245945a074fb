// The simulation functions: sim (event-driven), dsmc and the snapshot reader. Each mirrors the command of the same
// name; the runs release the GIL and report progress to an optional Python callable.
#include <fmt/format.h>

#include <chrono>
#include <exception>
#include <filesystem>
#include <mutex>
#include <optional>
#include <utility>

#include "common.hpp"
#include "roughcool/compare/analyze.hpp"
#include "roughcool/sim/dsmc.hpp"
#include "roughcool/sim/run.hpp"
#include "roughcool/sim/snapshot.hpp"
#include "roughcool/theory/error.hpp"
#include "roughcool/theory/output_file.hpp"

namespace roughcool::python {
namespace {

// Thrown out of a run when the progress callback raised: ends every replica at its next report.
struct ProgressAborted {};

// The library's progress reports (from any replica thread), passed on to a Python callable at most every 0.1 s and
// at the end. An exception raised by the callable ends the run; it is re-raised once the run has returned.
class ProgressRelay {
 public:
  explicit ProgressRelay(py::object callback) : callback_(std::move(callback)) {}
  sim::Progress function() {
    if (callback_.is_none()) return {};
    return [this](double f) { report(f); };
  }
  /// Re-raises the callable's exception (the GIL held).
  void rethrow() {
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  }

 private:
  void report(double f) {
    std::lock_guard<std::mutex> lock(m_);
    if (error_) throw ProgressAborted{};
    const auto now = std::chrono::steady_clock::now();
    if (f < 1.0 && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    py::gil_scoped_acquire gil;
    try {
      callback_(f);
    } catch (py::error_already_set&) {
      error_ = std::current_exception();
      throw ProgressAborted{};
    }
  }
  py::object callback_;
  std::mutex m_;
  std::exception_ptr error_;
  std::chrono::steady_clock::time_point last_{};
};

// The series options common to sim and dsmc; tau_first omitted: 0.01, or tau_max for a shorter run.
void series_options(sim::SeriesOptions& o, double tau_max, const py::object& out, const py::object& snapshot_tau,
                    int points_per_decade, const py::object& tau_first) {
  o.tau_max = tau_max;
  o.points_per_decade = points_per_decade;
  if (!tau_first.is_none())
    o.tau_first = tau_first.cast<double>();
  else if (tau_max > 0.0 && o.tau_first > tau_max)
    o.tau_first = tau_max;
  if (!snapshot_tau.is_none()) o.snapshot_tau = to_vector(snapshot_tau);
  if (!out.is_none()) o.dir = py::str(out).cast<std::string>();
  if (o.dir.empty() && !o.snapshot_tau.empty())
    throw InputError("snapshot_tau needs an output directory: give out='DIR' as well");
}

py::dict rows_dict(const sim::RunResult& r) {
  std::vector<double> tau, T, R, c;
  for (const auto& row : r.rows) tau.push_back(row.tau), T.push_back(row.T), R.push_back(row.R), c.push_back(row.collisions_per_particle);
  py::dict d;
  d["tau"] = to_array(tau);
  d["T"] = to_array(T);
  d["R"] = to_array(R);
  d["collisions_per_particle"] = to_array(c);
  d["snapshots"] = r.snapshots;
  d["collisions"] = r.collisions;
  d["stopped_by"] = std::string(enum_name(r.stopped_by));
  if (r.stopped_by == sim::RunResult::StoppedBy::collapse) {
    d["stopped_at_tau"] = r.stopped_at_tau;
    d["stop_message"] = r.stop_message;
  }
  return d;
}

// One replica: its rows. More: the means over the replicas with their standard errors (columns as the command's
// series file), each replica's own dict under "replicas", every snapshot file under "snapshots".
template <class Result>
py::dict series_dict(const std::vector<Result>& results, Provenance& meta) {
  if (results.size() == 1) return rows_dict(results[0]);
  const auto means = sim::replica_means(results);
  const char* columns[] = {"tau", "T", "T_se", "R", "R_se", "collisions_per_particle", "collisions_per_particle_se"};
  py::dict d;
  for (std::size_t c = 0; c < 7; ++c) {
    std::vector<double> col;
    for (const auto& row : means) col.push_back(row[c]);
    d[columns[c]] = to_array(col);
  }
  meta.set("statistics", "mean over replicas and standard error (sample sd / sqrt(M))");
  py::list replicas, snapshots;
  std::uint64_t collisions = 0;
  bool collapsed = false;
  for (const auto& r : results) {
    replicas.append(rows_dict(r));
    for (const auto& s : r.snapshots) snapshots.append(s);
    collisions += r.collisions;
    collapsed = collapsed || r.stopped_by == sim::RunResult::StoppedBy::collapse;
  }
  d["replicas"] = replicas;
  d["snapshots"] = snapshots;
  d["collisions"] = collisions;
  d["stopped_by"] = std::string(
      enum_name(collapsed ? sim::RunResult::StoppedBy::collapse : sim::RunResult::StoppedBy::tau_max));
  return d;
}

// Runs `run` with the GIL released; the callable's exception, if it raised, instead of the run's end.
template <class Run>
auto without_gil(ProgressRelay& relay, Run&& run) {
  try {
    py::gil_scoped_release release;
    return run();
  } catch (const ProgressAborted&) {
    relay.rethrow();
    throw;
  }
}

py::dict sim_py(double eps, double mu, double beta0, double q, double beta_min, const py::object& N, double phi,
                double cohesion, double tc, double equilibration, double epoch, double collapse_ratio,
                double tau_max, const py::object& out, const py::object& snapshot_tau, int points_per_decade,
                const py::object& tau_first, const py::object& seed, const py::object& replicas_in, int threads,
                bool force, bool resume, bool check, double checkpoint_every, const std::string& queue,
                const py::object& progress) {
  sim::Params p;
  p.material = material(eps, mu, beta0, q, beta_min);
  p.N = count_arg("N", N, 2, 1073741824.0);
  p.phi = phi;
  p.cohesion.kappa = cohesion;
  p.tc = tc;
  p.equilibration = equilibration;
  p.epoch = epoch;
  p.collapse_ratio = collapse_ratio;
  p.seed = seed_arg("seed", seed);
  p.queue = enum_arg<sim::QueueKind>("queue", queue);
  sim::RunOptions o;
  series_options(o, tau_max, out, snapshot_tau, points_per_decade, tau_first);
  o.checkpoint_seconds = checkpoint_every;
  o.checkpoints = !o.dir.empty();
  o.resume = resume;
  o.check = check;
  const int replicas = static_cast<int>(count_arg("replicas", replicas_in, 1, sim::max_replicas));
  if (force && resume) throw InputError("force and resume exclude each other: resume continues the run in out");
  sim::validate_replicas(replicas, threads);
  sim::validate(p);
  sim::validate(o);

  std::optional<sim::RunDirectory> dir;
  if (!o.dir.empty()) {
    dir.emplace(o.dir, resume ? sim::DirectoryUse::resume : force ? sim::DirectoryUse::replace : sim::DirectoryUse::fresh);
    create_output_directory(o.dir);
  }
  ProgressRelay relay(progress);
  std::string collapse;
  const auto results = without_gil(relay, [&] {
    try {
      return sim::run_replicas(p, o, replicas, threads, relay.function());
    } catch (const sim::RunCollapsed& e) {
      collapse = e.what();
      return e.results();
    }
  });
  if (dir) dir->keep();
  Provenance meta = sim::run_provenance(p, o);
  meta.set("replicas", replicas);
  py::dict d = series_dict(results, meta);
  std::uint64_t tce = 0;
  for (const auto& r : results) tce += r.tc_elastic;
  meta.set("collisions", d["collisions"].cast<std::uint64_t>()).set("tc_elastic_collisions", tce);
  d["provenance"] = provenance_dict(meta);
  if (!collapse.empty())
    PyErr_WarnEx(PyExc_RuntimeWarning, ("inelastic collapse: " + collapse + " (the rows before it are returned)").c_str(), 1);
  return d;
}

py::dict dsmc_py(double eps, double mu, double beta0, double q, double beta_min, const py::object& N, double R0,
                 double cohesion, double epoch, double tau_max, const py::object& out, const py::object& snapshot_tau,
                 int points_per_decade, const py::object& tau_first, const py::object& seed,
                 const py::object& replicas_in, int threads, bool force, const py::object& progress) {
  sim::DsmcParams p;
  p.material = material(eps, mu, beta0, q, beta_min);
  p.N = count_arg("N", N, 2, 1073741824.0);
  p.R0 = R0;
  p.cohesion.kappa = cohesion;
  p.epoch = epoch;
  p.seed = seed_arg("seed", seed);
  sim::SeriesOptions o;
  series_options(o, tau_max, out, snapshot_tau, points_per_decade, tau_first);
  const int replicas = static_cast<int>(count_arg("replicas", replicas_in, 1, sim::max_replicas));
  sim::validate_replicas(replicas, threads);
  sim::validate(p);
  sim::validate(o);

  std::optional<sim::RunDirectory> dir;
  if (!o.dir.empty()) {
    dir.emplace(o.dir, force ? sim::DirectoryUse::replace : sim::DirectoryUse::fresh);
    create_output_directory(o.dir);
  }
  ProgressRelay relay(progress);
  const auto results = without_gil(relay, [&] { return sim::run_dsmc_replicas(p, o, replicas, threads, relay.function()); });
  if (dir) dir->keep();
  Provenance meta = sim::dsmc_provenance(p, o);
  meta.set("replicas", replicas);
  py::dict d = series_dict(results, meta);
  meta.set("collisions", d["collisions"].cast<std::uint64_t>());
  d["provenance"] = provenance_dict(meta);
  return d;
}

// "key: value" lines as a dict; values that read as numbers become numbers.
py::dict provenance_lines(const std::string& text) {
  py::dict d;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    const std::string line = text.substr(at, end - at);
    at = end + 1;
    const std::size_t colon = line.find(": ");
    if (colon == std::string::npos) continue;
    const std::string value = line.substr(colon + 2);
    try {
      d[py::str(line.substr(0, colon))] = to_python(nlohmann::ordered_json::parse(value));
    } catch (const nlohmann::json::exception&) {
      d[py::str(line.substr(0, colon))] = value;
    }
  }
  return d;
}

py::dict read_snapshot_py(const py::object& path) {
  const std::string file = py::str(path).cast<std::string>();
  const sim::Snapshot s = [&] {
    py::gil_scoped_release release;
    return sim::read_snapshot(file);
  }();
  const auto n = static_cast<py::ssize_t>(s.N);
  py::array_t<double> v({n, py::ssize_t{3}}), w({n, py::ssize_t{3}});
  for (py::ssize_t i = 0; i < 3 * n; ++i) {
    v.mutable_data()[i] = s.v[static_cast<std::size_t>(i)] / s.scale;
    w.mutable_data()[i] = s.w[static_cast<std::size_t>(i)] / s.scale;
  }
  py::dict d;
  d["N"] = s.N;
  d["tau"] = s.tau;
  d["T_tr"] = s.T_tr;
  d["T_rot"] = s.T_rot;
  d["q"] = s.q;
  d["seed"] = s.seed;
  d["stream"] = s.stream;
  d["collisions"] = s.collisions;
  d["velocity"] = v;
  d["angular_velocity"] = w;
  // Positions and particle numbers: event-driven snapshots in HDF5; None where the snapshot has none.
  if (!s.r.empty()) {
    py::array_t<double> r({n, py::ssize_t{3}});
    std::copy(s.r.begin(), s.r.end(), r.mutable_data());
    d["position"] = r;
  } else {
    d["position"] = py::none();
  }
  py::array_t<std::uint64_t> id(n);
  for (py::ssize_t i = 0; i < n; ++i)
    id.mutable_data()[i] = s.id.empty() ? static_cast<std::uint64_t>(i) : s.id[static_cast<std::size_t>(i)];
  d["id"] = id;
  d["box_length"] = s.box_length > 0 ? py::object(py::float_(s.box_length)) : py::object(py::none());
  d["phi"] = s.phi > 0 ? py::object(py::float_(s.phi)) : py::object(py::none());
  d["provenance"] = provenance_lines(s.provenance);
  return d;
}

py::dict analyze_py(const py::object& snapshots, const py::object& grid) {
  std::vector<std::string> files;
  if (py::isinstance<py::str>(snapshots) || py::hasattr(snapshots, "__fspath__"))
    files.push_back(py::str(snapshots).cast<std::string>());
  else
    for (const auto& f : snapshots) files.push_back(py::str(f).cast<std::string>());
  if (files.empty()) throw InputError("analyze: give one or more snapshot files");
  compare::AnalyzeOptions o;
  // The grid is checked before any file is read: a bad value costs no reading of large files.
  o.grid = static_cast<int>(count_arg("grid", grid, compare::min_analyze_grid, compare::max_analyze_grid));
  const nlohmann::ordered_json j = [&] {
    py::gil_scoped_release release;
    std::vector<sim::Snapshot> snaps;
    for (const auto& f : files) snaps.push_back(sim::read_snapshot(f));
    return compare::analysis_json(compare::analyze_snapshots(snaps, files, o));
  }();
  Provenance meta = Provenance::for_command("analyze");
  meta.set("snapshots", files.size()).set("grid", o.grid);
  meta.set("method", "moments, KS tests and census of the spins; cell averages and Fourier modes at 2 pi/L "
                     "(docs/analyze.md)");
  py::dict d = to_python(j);
  d["provenance"] = provenance_dict(meta);
  return d;
}

constexpr const char* series_doc = R"(
Output times: tau = 0 and points_per_decade log-spaced values per decade from tau_first (default 0.01, or tau_max
for a shorter run) to tau_max, in tau = nu sqrt(T_tr(0)) t. out: a directory for snapshots at snapshot_tau (and
checkpoints); None writes nothing. replicas M: independent runs with stream ids 0..M-1 on `threads` threads
(0 = all cores; results do not depend on it). progress: a callable taking the fraction of the run's collisions
done, in [0, 1], called at most every 0.1 s from the run's threads (with the GIL); an exception it raises ends the
run and is re-raised. The GIL is released while the run goes on.

Returns a dict like the command's series file: arrays tau, T, R, collisions_per_particle (T = T_tr/T_tr(0),
R = T_rot/T_tr(0)); with M > 1 replica means with standard errors (T_se, R_se, ...) and each replica's own dict
under "replicas"; snapshots (the files written), collisions, stopped_by, provenance.)";

}  // namespace

void bind_sim(py::module_& m) {
  static const std::string sim_doc = std::string(R"(Event-driven simulation of a freely cooling gas of rough spheres (the paper's protocol, Sec. 3.2).

N spheres at volume fraction phi (default 0.012625: the paper's rho = 0.101 read with a the diameter, as the command
line's sim, report and paper; 0.101 is the radius reading) start on a simple-cubic lattice, equilibrate as elastic smooth spheres for
`equilibration` collisions per particle, then cool with the material (eps, mu, beta0, q, beta_min) and cohesion
kappa of Eq. (31) (units sqrt(T_tr(0))^(6/5)). tc: the t_c model duration in tau (0 = off). A run stops early at
inelastic collapse (collision rate above collapse_ratio times Enskog's): a RuntimeWarning, and the rows before it
are returned with stopped_by = 'inelastic collapse'. resume continues the run whose checkpoint is in out.
)") + series_doc;
  m.def("sim", &sim_py, py::kw_only(), ROUGHCOOL_MATERIAL_ARGS, py::arg("N") = 3250, py::arg("phi") = sim::paper_packing_fraction(sim::PaperDensity::diameter),
        py::arg("cohesion") = 0.0, py::arg("tc") = 0.0, py::arg("equilibration") = sim::Params{}.equilibration,
        py::arg("epoch") = sim::Params{}.epoch, py::arg("collapse_ratio") = sim::Params{}.collapse_ratio,
        py::arg("tau_max"), py::arg("out") = py::none(), py::arg("snapshot_tau") = py::none(),
        py::arg("points_per_decade") = sim::SeriesOptions{}.points_per_decade, py::arg("tau_first") = py::none(),
        py::arg("seed") = 1, py::arg("replicas") = 1, py::arg("threads") = 0, py::arg("force") = false,
        py::arg("resume") = false, py::arg("check") = false,
        py::arg("checkpoint_every") = sim::RunOptions{}.checkpoint_seconds, py::arg("queue") = "calendar",
        py::arg("progress") = py::none(), sim_doc.c_str());

  static const std::string dsmc_doc = std::string(R"(DSMC of the spatially homogeneous Boltzmann-Enskog equation of rough spheres.

N particles start Maxwellian with T_tr = 1 and T_rot = R0 (in [0, 1e6]); no positions (exact molecular chaos, no
clustering, non-Gaussian velocities allowed). epoch: collisions per particle between velocity rescalings.
)") + series_doc;
  m.def("dsmc", &dsmc_py, py::kw_only(), ROUGHCOOL_MATERIAL_ARGS, py::arg("N") = 20000, py::arg("R0") = 0.0,
        py::arg("cohesion") = 0.0, py::arg("epoch") = sim::DsmcParams{}.epoch, py::arg("tau_max"),
        py::arg("out") = py::none(), py::arg("snapshot_tau") = py::none(),
        py::arg("points_per_decade") = sim::SeriesOptions{}.points_per_decade, py::arg("tau_first") = py::none(),
        py::arg("seed") = 1, py::arg("replicas") = 1, py::arg("threads") = 0, py::arg("force") = false,
        py::arg("progress") = py::none(), dsmc_doc.c_str());

  m.def("read_snapshot", &read_snapshot_py, py::arg("path"),
        R"(Reads a snapshot file written by sim() or dsmc() (or `roughcool sim/dsmc --snapshot-tau`).

Returns a dict: velocity and angular_velocity as (N, 3) arrays in physical units (sqrt(T_tr(0)/m), and
sqrt(T_tr(0)/m)/a), N, tau, T_tr and T_rot (units of T_tr(0)), q, seed, stream, collisions, and provenance (the
parameters of the run that wrote it); event-driven snapshots also position ((N, 3), units of the diameter, in
[0, box_length)), box_length and phi (None for DSMC); id, the particle number of each row. HDF5 files and the binary
format of earlier versions are read. ValueError naming the file if it is missing, foreign or corrupt.)");

  m.def("analyze", &analyze_py, py::arg("snapshots"), py::kw_only(), py::arg("grid") = compare::AnalyzeOptions{}.grid,
        R"(What snapshots say about the homogeneous cooling state, like `roughcool analyze --json` (docs/analyze.md).

snapshots: one file or a list of files of one run. grid: cells per side of the spatial analysis, in [2, 100].
Returns a dict: velocity statistics (kurtosis, Sonine a20, a02, a11, <P2>), the ln|omega| distribution with KS
tests against a log-normal and a Maxwellian, the fast-spinner census and the persistence of the top spinners, and
with positions the spatial structure (flow energy, modes at 2 pi/L, cell density variance, homogeneity); several
snapshots give means with standard errors (<name>_se); "snapshots" lists the files with their tau; provenance.)");
}

}  // namespace roughcool::python
