#include "roughcool/sim/protocol.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <thread>

#include <unistd.h>

#include "byte_codec.hpp"
#include "roughcool/theory/output_file.hpp"

namespace roughcool::sim {

void validate(const SeriesOptions& o) {
  if (!(o.tau_max > 0.0 && std::isfinite(o.tau_max))) throw InvalidParameter("tau-max", "(0, inf)", o.tau_max);
  if (o.points_per_decade < 1 || o.points_per_decade > max_points_per_decade)
    throw InvalidParameter("points-per-decade", fmt::format("[1, {}]", max_points_per_decade), o.points_per_decade);
  if (!(o.tau_first > 0.0 && o.tau_first <= o.tau_max))
    throw InvalidParameter("tau-first", fmt::format("(0, tau_max = {}]", o.tau_max), o.tau_first);
  for (std::size_t i = 0; i < o.snapshot_tau.size(); ++i) {
    const double t = o.snapshot_tau[i];
    if (!(t > 0.0 && t <= o.tau_max)) throw InvalidParameter("snapshot-tau", "values in (0, tau_max]", t);
    if (i > 0 && !(t > o.snapshot_tau[i - 1])) throw InvalidParameter("snapshot-tau", "strictly increasing", t);
  }
}

Provenance& record_series(Provenance& p, const SeriesOptions& o, std::uint64_t seed, std::uint64_t stream,
                          std::string_view tau_definition) {
  return p.set("tau_max", o.tau_max)
      .set("points_per_decade", o.points_per_decade)
      .set("tau_first", o.tau_first)
      .set("seed", seed)
      .set("stream", stream)
      .set("tau_definition", std::string(tau_definition))
      .set("T_definition", "T = T_tr/T_tr(0), R = T_rot/T_tr(0), about the mean velocity / angular velocity");
}

std::vector<double> tau_grid(const SeriesOptions& o) {
  std::vector<double> g{0.0};
  const double ppd = o.points_per_decade;
  // Integer k keeps the points reproducible: tau_k = 10^(k/ppd).
  for (long k = static_cast<long>(std::ceil(ppd * std::log10(o.tau_first) - 1e-9));; ++k) {
    const double t = std::pow(10.0, static_cast<double>(k) / ppd);
    if (t >= o.tau_max * (1 - 1e-12)) break;
    g.push_back(t);
  }
  g.push_back(o.tau_max);
  return g;
}

std::string snapshot_name(std::size_t k, double tau) { return fmt::format("snapshot_{:03d}_tau_{:.6g}.h5", k, tau); }

double work_fraction(double tau, double T_tr, double tau_max) {
  if (!(tau > 0.0 && T_tr > 0.0)) return 0.0;
  const double gamma = std::max(0.0, (1.0 / std::sqrt(T_tr) - 1.0) / tau);
  const double f = gamma * tau_max > 1e-8 ? std::log1p(gamma * tau) / std::log1p(gamma * tau_max) : tau / tau_max;
  return std::clamp(f, 0.0, 1.0);
}

std::vector<std::vector<double>> replica_means(const std::vector<const std::vector<Row>*>& r) {
  std::vector<std::vector<double>> out;
  if (r.empty()) return out;
  const std::size_t M = r.size();
  std::size_t rows = r[0]->size();  // the grid points every replica reached
  for (const auto* rr : r) rows = std::min(rows, rr->size());
  for (std::size_t i = 0; i < rows; ++i) {
    double m[3] = {0, 0, 0}, s2[3] = {0, 0, 0};
    for (const auto* rr : r) {
      const Row& x = (*rr)[i];
      m[0] += x.T;
      m[1] += x.R;
      m[2] += x.collisions_per_particle;
    }
    for (double& x : m) x /= static_cast<double>(M);
    for (const auto* rr : r) {
      const Row& x = (*rr)[i];
      const double d[3] = {x.T - m[0], x.R - m[1], x.collisions_per_particle - m[2]};
      for (int c = 0; c < 3; ++c) s2[c] += d[c] * d[c];
    }
    // Standard error of the mean: sample standard deviation / sqrt(M); 0 for a single replica.
    double se[3];
    for (int c = 0; c < 3; ++c) se[c] = M > 1 ? std::sqrt(s2[c] / static_cast<double>(M - 1) / static_cast<double>(M)) : 0.0;
    out.push_back({(*r[0])[i].tau, m[0], se[0], m[1], se[1], m[2], se[2]});
  }
  return out;
}

double haff_collisions_per_particle(double eps, double tau_max) {
  const double g = (1.0 - eps * eps) / 8.0;
  return g * tau_max < 1e-8 ? 0.75 * tau_max : 0.75 * std::log1p(g * tau_max) / g;
}

CollisionEstimate haff_collision_estimate(double eps) {
  return {[eps](double tau) { return haff_collisions_per_particle(eps, tau); }, fmt::format("Haff's law at eps = {}", eps)};
}

CollisionEstimate estimate_or_haff(const CollisionEstimate& estimate, double eps) {
  return estimate.per_particle ? estimate : haff_collision_estimate(eps);
}

double estimated_run_collisions(std::size_t N, const CollisionEstimate& estimate, double tau_max, int replicas,
                                double setup_per_particle) {
  // A collision counts for both its particles.
  return 0.5 * static_cast<double>(N) * replicas * (setup_per_particle + estimate.per_particle(tau_max));
}

void check_run_cost(std::size_t N, const CollisionEstimate& estimate, double tau_max, int replicas,
                    double setup_per_particle) {
  const double particles = static_cast<double>(N) * replicas, collisions_per_particle = 2.0 * max_run_collisions / particles;
  if (estimated_run_collisions(N, estimate, tau_max, replicas, setup_per_particle) <= max_run_collisions) return;
  if (setup_per_particle > collisions_per_particle / 2)
    throw InvalidParameter("equilibration",
                           fmt::format("[0, {:.3g}] collisions per particle for {} particles x {} replica{} (about {:g} "
                                       "collisions at most, half of them for the equilibration)",
                                       collisions_per_particle / 2, N, replicas, replicas == 1 ? "" : "s",
                                       max_run_collisions),
                           setup_per_particle);
  // The longest tau_max within the budget: bisection in ln tau (the estimate grows with tau).
  const double per_particle = collisions_per_particle - setup_per_particle;
  double lo = 0.0, hi = std::log(tau_max);  // estimate(e^lo) <= per_particle < estimate(e^hi) once lo is found
  for (int i = 0; i < 100 && estimate.per_particle(std::exp(lo)) > per_particle; ++i) lo -= 10.0;
  for (int i = 0; i < 100 && hi - lo > 1e-6; ++i) {
    const double mid = 0.5 * (lo + hi);
    (estimate.per_particle(std::exp(mid)) <= per_particle ? lo : hi) = mid;
  }
  throw InvalidParameter("tau-max",
                         fmt::format("(0, {:.3g}] for {} particles x {} replica{} (about {:g} collisions at most, "
                                     "by {})",
                                     std::exp(lo), N, replicas, replicas == 1 ? "" : "s", max_run_collisions,
                                     estimate.model),
                         tau_max);
}

void validate_replicas(int replicas, int threads) {
  if (replicas < 1 || replicas > max_replicas)
    throw InvalidParameter("replicas", fmt::format("an integer in [1, {}]", max_replicas), replicas);
  if (threads < 0 || threads > max_threads)
    throw InvalidParameter("threads", fmt::format("an integer in [0, {}] (0 = all cores)", max_threads), threads);
}

namespace detail {

std::vector<StopPoint> stop_points(const SeriesOptions& opts) {
  const std::vector<double> grid = tau_grid(opts);
  std::vector<StopPoint> stops;
  for (std::size_t a = 0, b = 0; a < grid.size() || b < opts.snapshot_tau.size();) {
    if (b == opts.snapshot_tau.size() || (a < grid.size() && grid[a] < opts.snapshot_tau[b])) {
      stops.push_back({grid[a++], true, -1});
    } else if (a < grid.size() && grid[a] == opts.snapshot_tau[b]) {
      stops.push_back({grid[a++], true, static_cast<int>(b++)});
    } else {
      stops.push_back({opts.snapshot_tau[b], false, static_cast<int>(b)});
      ++b;
    }
  }
  return stops;
}

std::size_t resume_stop(const std::vector<StopPoint>& stops, double tau, const std::vector<Row>& rows,
                        const std::string& path) {
  // The checkpoint was taken on the way to the first stop at or after its tau; the rows before that stop are in
  // it (the tau_max row of the run that wrote it never is).
  std::size_t next = 0, nrows = 0;
  for (; next < stops.size() && stops[next].tau < tau; ++next) {
    if (!stops[next].row) continue;
    if (nrows >= rows.size() || rows[nrows].tau != stops[next].tau) break;
    ++nrows;
  }
  if (nrows != rows.size() || (next < stops.size() && stops[next].tau < tau))
    throw InputError(fmt::format("checkpoint '{}' does not match this time grid (its rows are at other times: "
                                 "resume with the points-per-decade and tau-first of the run that wrote it)",
                                 path));
  return next;
}

void for_each_replica(int replicas, int threads, const std::function<void(int)>& job) {
  const int nt = concurrent_replicas(replicas, threads);
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(replicas));
  std::atomic<int> next{0};
  auto worker = [&] {
    for (;;) {
      const int k = next.fetch_add(1);
      if (k >= replicas) return;
      try {
        job(k);
      } catch (...) {
        errors[static_cast<std::size_t>(k)] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < nt; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

std::string make_replica_dir(const std::string& dir, int k) {
  const std::string d = (std::filesystem::path(dir) / fmt::format("replica_{:03d}", k)).string();
  std::error_code ec;
  std::filesystem::create_directories(d, ec);
  if (ec) throw InputError(fmt::format("cannot create directory '{}': {}", d, ec.message()));
  return d;
}


namespace {

// A number from a line "KEY: VALUE kB" of /proc/meminfo, in bytes (0 if absent).
double meminfo_bytes(const std::string& key) {
  std::ifstream in("/proc/meminfo");
  std::string name, unit;
  double value = 0;
  while (in >> name >> value) {
    std::getline(in, unit);
    if (name == key + ":") return value * 1024.0;
  }
  return 0.0;
}

// The cgroup (v2) limit of this process's group less what the group uses, in bytes (0 if none is set).
double cgroup_room_bytes() {
  std::ifstream max_in("/sys/fs/cgroup/memory.max"), cur_in("/sys/fs/cgroup/memory.current");
  std::string max_text;
  double current = 0;
  if (!(max_in >> max_text) || max_text == "max" || !(cur_in >> current)) return 0.0;
  const double limit = std::strtod(max_text.c_str(), nullptr);
  return limit > current ? limit - current : 1.0;
}

}  // namespace

double available_memory_bytes() {
  double memory = meminfo_bytes("MemAvailable");
  if (memory <= 0) {
    const long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGE_SIZE);
    memory = pages > 0 && size > 0 ? static_cast<double>(pages) * static_cast<double>(size) : 0.0;
  }
  if (const double room = cgroup_room_bytes(); room > 0 && (memory <= 0 || room < memory)) memory = room;
  return memory;
}

void check_memory(const char* name, std::size_t count, double bytes_each, int concurrent) {
  const double memory = available_memory_bytes();
  if (memory <= 0) return;
  const double need = static_cast<double>(count) * bytes_each * concurrent;
  if (need <= memory) return;
  const auto most = static_cast<std::uint64_t>(memory / (bytes_each * concurrent));
  throw InvalidParameter(name,
                         fmt::format("<= {} on this machine now ({:.3g} GB of memory available, about {:.0f} bytes each{})", most,
                                     memory / 1e9, bytes_each,
                                     concurrent > 1 ? fmt::format(", {} replicas at once", concurrent) : ""),
                         static_cast<double>(count));
}

int concurrent_replicas(int replicas, int threads) {
  const int hw = std::max(1u, std::thread::hardware_concurrency());
  return std::min(replicas, threads == 0 ? hw : threads);
}

void write_checkpoint(const std::string& path, std::string_view magic, std::uint32_t version,
                      const std::string& payload) {
  std::string head(magic), tail;
  put(head, version);
  put<std::uint32_t>(head, 0);
  put<std::uint64_t>(head, payload.size());
  put(tail, crc32(payload.data(), payload.size()));
  write_file_atomically(path, {head, payload, tail});
}

std::string read_checkpoint(const std::string& path, std::string_view magic, std::uint32_t version) {
  const std::string b = read_file(path, "checkpoint");
  const auto bad = [&](const std::string& why) { return InputError(fmt::format("checkpoint '{}' {}", path, why)); };
  if (b.size() < 24 || b.compare(0, magic.size(), magic) != 0) throw bad("is not a roughcool checkpoint");
  std::size_t pos = 8;
  if (get<std::uint32_t>(b, pos) != version) throw bad("has an unknown format version");
  if (get<std::uint32_t>(b, pos) != 0) throw bad("is corrupt (reserved header field)");
  const auto n = get<std::uint64_t>(b, pos);
  if (n != b.size() - 24 - 4) throw bad("is truncated or corrupt");
  std::string payload = b.substr(24, n);
  std::size_t cpos = 24 + n;
  if (get<std::uint32_t>(b, cpos) != crc32(payload.data(), payload.size())) throw bad("is corrupt (checksum mismatch)");
  return payload;
}

void Checkpointer::write() {
  write_checkpoint(plan_->path, plan_->magic, plan_->version, payload_);
  pending_ = false;
}

}  // namespace detail

namespace {
namespace fs = std::filesystem;

// What a run writes into its directory (the CSV names are the commands').
bool run_file(const fs::directory_entry& e) {
  const std::string n = e.path().filename().string();
  const bool digits = n.size() == 11 && n.compare(0, 8, "replica_") == 0 &&
                      std::all_of(n.begin() + 8, n.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (digits) return e.is_directory();
  // Only files the runs write: a directory or a file of the user's that merely shares a name pattern is not one
  // (replacing a run must never delete them).
  if (!e.is_regular_file()) return false;
  // snapshot_kkk_tau_T.h5 (snapshot_name()), or .bin from older runs.
  const bool snapshot = n.size() > 17 && n.compare(0, 9, "snapshot_") == 0 &&
                        std::all_of(n.begin() + 9, n.begin() + 12, [](char c) { return c >= '0' && c <= '9'; }) &&
                        n.compare(12, 5, "_tau_") == 0 &&
                        (n.compare(n.size() - 4, 4, ".bin") == 0 || n.compare(n.size() - 3, 3, ".h5") == 0);
  return snapshot || n == "checkpoint.bin" || n == "timeseries.csv" || n == "series.csv" ||
         n == "local_temperature.csv";
}
}  // namespace

RunDirectory::RunDirectory(std::string dir, DirectoryUse use) : dir_(std::move(dir)) {
  std::error_code ec;
  existed_ = fs::exists(dir_, ec);
  if (!existed_ || use == DirectoryUse::resume || !fs::is_directory(dir_, ec)) return;
  std::vector<fs::path> found;
  for (const auto& e : fs::directory_iterator(dir_, ec))
    if (run_file(e)) found.push_back(e.path());
  if (found.empty()) return;
  std::sort(found.begin(), found.end());
  if (use == DirectoryUse::fresh) {
    // Only a run that left a checkpoint can be resumed (DSMC runs leave none).
    const bool resumable = std::any_of(found.begin(), found.end(),
                                       [](const fs::path& f) { return f.filename() == "checkpoint.bin"; });
    throw DirectoryInUse(fmt::format("output directory '{}' holds another run's files ({}{}): {}replace its files "
                                     "or choose another directory",
                                     dir_, found.front().filename().string(), found.size() > 1 ? ", ..." : "",
                                     resumable ? "resume that run, " : ""),
                         resumable);
  }
  for (const auto& f : found) {
    fs::remove_all(f, ec);
    if (ec) throw InputError(fmt::format("cannot remove '{}': {}", f.string(), ec.message()));
  }
}

RunDirectory::~RunDirectory() {
  if (keep_ || existed_) return;
  std::error_code ec;
  if (fs::is_directory(dir_, ec) && fs::is_empty(dir_, ec)) fs::remove(dir_, ec);
}

}  // namespace roughcool::sim
