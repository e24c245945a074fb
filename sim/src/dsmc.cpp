#include "roughcool/sim/dsmc.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>
#include <numbers>

#include "particle_math.hpp"
#include "roughcool/sim/snapshot.hpp"
#include "roughcool/theory/error.hpp"

namespace roughcool::sim {

void validate(const DsmcParams& p) {
  // Two equal spheres receive equal spin changes in every collision, so with only each other to meet their spin
  // difference, and with it the rotational temperature about the mean spin, could never change.
  if (p.N < 3) throw InvalidParameter("N", "an integer >= 3 (with 2 spheres the spin about the mean never changes)",
                                      static_cast<double>(p.N));
  detail::check_memory("N", p.N, dsmc_bytes_per_particle, 1);
  validate(p.material);
  validate(p.cohesion);
  if (!(p.R0 >= 0.0 && p.R0 <= dsmc_max_R0)) throw InvalidParameter("R0", fmt::format("[0, {:g}]", dsmc_max_R0), p.R0);
  // Each rescaling is O(N): below 0.01 collisions per particle it would cost more than the collisions themselves.
  if (!(p.epoch >= 1e-2 && p.epoch <= 1e6)) throw InvalidParameter("epoch", "[0.01, 1e6] collisions per particle", p.epoch);
  if (enum_name(p.pairing) == "?")
    throw InvalidParameter("pairing", enum_choices<DsmcPairing>(), static_cast<double>(p.pairing));
  if (!(p.group >= dsmc_min_group && p.group <= dsmc_max_group))
    throw InvalidParameter("group", fmt::format("[{:g}, {:g}] particles", dsmc_min_group, dsmc_max_group), p.group);
  if (p.pairing == DsmcPairing::grouped && p.N > 4294967295u)
    throw InvalidParameter("N", "[3, 4294967295] with grouped pairing", static_cast<double>(p.N));
  if (!(p.regroup >= dsmc_min_regroup && p.regroup <= dsmc_max_regroup))
    throw InvalidParameter("regroup", fmt::format("[{:g}, {:g}] collisions per particle", dsmc_min_regroup,
                                                  dsmc_max_regroup), p.regroup);
}

// Per particle the Enskog collision frequency is (3/4) sqrt(T) per unit tau. With the kernel C max(0, -u.n),
// n uniform, E_n max(0, -u.n) = |u|/4 and E|u| = 4 sqrt(T/pi) for u ~ N(0, 2T): a particle meets N - 1 partners,
// so its frequency is (N - 1) C sqrt(T/pi) = (3/4) sqrt(T) -> C = 3 sqrt(pi) / (4 (N - 1)). The same C makes the
// energy balance equal to hcs_montecarlo.hpp's dT/dtau = (sqrt(pi)/4) E[max(0,-g_n) dE] (docs/dsmc.md).
double dsmc_rate_constant(std::size_t N) {
  return 3.0 * std::sqrt(std::numbers::pi) / (4.0 * static_cast<double>(N - 1));
}

namespace {
double sq3(const double* x) { return x[0] * x[0] + x[1] * x[1] + x[2] * x[2]; }
}  // namespace

Dsmc::Dsmc(const DsmcParams& p)
    : p_(p), rng_(p.seed, p.stream), rule_((validate(p), p.material), p.cohesion), inertia_(p.material.q / 4.0) {
  const std::size_t N = p_.N;
  v_.resize(3 * N);
  w_.resize(3 * N);
  for (auto& x : v_) x = rng_.normal();
  for (auto& x : w_) x = rng_.normal();
  // Zero total momentum (and mean spin), then T_tr = 1 and T_rot = R0 exactly: these define the units.
  auto centre_and_scale = [N](std::vector<double>& a, double target_sum_sq) {
    double m[3] = {0, 0, 0};
    for (std::size_t i = 0; i < N; ++i)
      for (int d = 0; d < 3; ++d) m[d] += a[3 * i + d];
    for (double& x : m) x /= static_cast<double>(N);
    double s = 0;
    for (std::size_t i = 0; i < N; ++i)
      for (int d = 0; d < 3; ++d) {
        a[3 * i + d] -= m[d];
        s += a[3 * i + d] * a[3 * i + d];
      }
    const double f = s > 0 ? std::sqrt(target_sum_sq / s) : 0.0;
    for (auto& x : a) x *= f;
  };
  centre_and_scale(v_, 3.0 * static_cast<double>(N));
  centre_and_scale(w_, p_.R0 * 3.0 * static_cast<double>(N) / inertia_);
  rescale();
  if (p_.pairing == DsmcPairing::grouped) {
    const double B = std::max(1.0, std::round(static_cast<double>(N) / p_.group));
    groups_.resize(static_cast<std::size_t>(B));
    fill_.resize(groups_.size());
    buf_.resize(3 * N);
    id_.resize(N);
    id_buf_.resize(N);
    for (std::size_t i = 0; i < N; ++i) id_[i] = static_cast<std::uint32_t>(i);
    regroup(false);
    for (auto& g : groups_) set_group_rate(g, tau_, 1.0);
  }
}

std::size_t Dsmc::index(std::size_t n) {
  // Lemire's multiply-high: uniform on [0, n) up to a bias n / 2^64 (< 1e-13 here).
  __extension__ using u128 = unsigned __int128;
  return static_cast<std::size_t>((static_cast<u128>(rng_.next_u64()) * n) >> 64);
}

void Dsmc::new_segment() {
  tau_seg_ = tau_;
  seg_k_ = 0;
  // Candidates arrive at rate (N(N-1)/2) C w_max_phys / 4 (majorant of C |u| / 4, the pair rate integrated over
  // the normal); w_max_phys = w_max / S. Time counter: each candidate advances tau by the inverse.
  const double N = static_cast<double>(p_.N);
  dtau_ = 8.0 * S_ / (N * (N - 1.0) * dsmc_rate_constant(p_.N) * w_max_);
}

void Dsmc::rescale() {
  const std::size_t N = p_.N;
  double s = 0;
  for (std::size_t i = 0; i < N; ++i) s += sq3(&v_[3 * i]);
  const double T_sim = s / (3.0 * static_cast<double>(N));
  if (!(T_sim > 0.0) || !std::isfinite(T_sim))
    throw SolverFailure(fmt::format("DSMC: translational temperature {} at tau = {}", T_sim, tau_));
  // Hard spheres are scale invariant: v -> f v with the time unit stretched by 1/f. Only cohesion has a velocity
  // scale, so kappa is converted.
  const double f = 1.0 / std::sqrt(T_sim);
  double vmax2 = 0;
  for (std::size_t i = 0; i < N; ++i) {
    for (int d = 0; d < 3; ++d) {
      v_[3 * i + d] *= f;
      w_[3 * i + d] *= f;
    }
    vmax2 = std::max(vmax2, sq3(&v_[3 * i]));
  }
  S_ *= f;
  rule_ = CollisionRule(p_.material, detail::cohesion_in_engine_units(p_.cohesion, S_));
  // |v_i - v_j| <= |v_i| + |v_j| <= 2 max_k |v_k|: a strict majorant for every pair, so the thinning is exact.
  w_max_ = 2.0 * std::sqrt(vmax2);
  new_segment();
  const auto per_epoch = static_cast<std::uint64_t>(std::ceil(p_.epoch * static_cast<double>(N) / 2.0));
  next_rescale_ = collisions_ + std::max<std::uint64_t>(1, per_epoch);
}

bool Dsmc::collide_pair(std::size_t i, std::size_t j, double wmax, double* vmax2) {
  double* vi = &v_[3 * i];
  double* vj = &v_[3 * j];
  const Vec3 u(vi[0] - vj[0], vi[1] - vj[1], vi[2] - vj[2]);
  const double un = u.norm();
  // Accept with |u| / w_max, then draw n from max(0, -u.n) on the sphere (Lambert's law about -u/|u|): together
  // exactly the kernel max(0, -u.n) / w_max with n uniform, with four times fewer rejections (docs/dsmc.md).
  if (!(rng_.uniform() * wmax < un)) return false;
  const Vec3 e = -u / un;
  const double c = std::sqrt(rng_.uniform());
  const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
  const double phi = 2.0 * std::numbers::pi * rng_.uniform();
  // Orthonormal basis about e (Duff et al. 2017, branchless).
  const double sign = std::copysign(1.0, e.z());
  const double aa = -1.0 / (sign + e.z());
  const double bb = e.x() * e.y() * aa;
  const Vec3 b1(1.0 + sign * e.x() * e.x() * aa, sign * bb, -sign * e.x());
  const Vec3 b2(bb, sign + e.y() * e.y() * aa, -e.y());
  const Vec3 n = c * e + s * (std::cos(phi) * b1 + std::sin(phi) * b2);
  double* wi = &w_[3 * i];
  double* wj = &w_[3 * j];
  PairState ps = detail::pack_pair(vi, vj, wi, wj);
  const CollisionOutcome out = rule_.apply(ps, n, 1.0);
  detail::unpack_pair(ps, vi, vj, wi, wj);
  dE_book_ += out.energy_change / (S_ * S_);
  ++collisions_;
  *vmax2 = std::max(sq3(vi), sq3(vj));
  return true;
}

void Dsmc::collide_candidate() {
  const std::size_t i = index(p_.N);
  std::size_t j = index(p_.N - 1);
  if (j >= i) ++j;
  double vmax2 = 0;
  if (!collide_pair(i, j, w_max_, &vmax2)) return;
  // Keep the majorant strict: a collision may make a particle faster than the current bound.
  const double smax = 2.0 * std::sqrt(vmax2);
  if (smax > w_max_) {
    w_max_ = smax;
    new_segment();
  }
}

// Grouped pairing (docs/dsmc.md, "Grouped pairing"). A group of n particles has pair rate constant
// C_n = 3 sqrt(pi) / (4 (n - 1)) (the uniform scheme's C for a gas of n), so its candidates arrive at
// (n (n-1)/2) C_n w_max / 4 = 3 sqrt(pi) n w_max / 32, and each of its particles collides as often as in the
// uniform scheme whatever n is.
void Dsmc::set_group_rate(Group& g, double t0, double first) {
  const double n = static_cast<double>(g.size);
  g.dtau = g.size >= 2 && g.w_max > 0 ? 32.0 * S_ / (3.0 * std::sqrt(std::numbers::pi) * n * g.w_max) : infinity;
  // A new segment whose first candidate is `first` candidate intervals after t0.
  g.tau_seg = std::isfinite(g.dtau) ? t0 + (first - 1.0) * g.dtau : t0;
  g.seg_k = 0;
}

void Dsmc::regroup(bool rescale_due) {
  const std::size_t N = p_.N, B = groups_.size();
  // Each particle to a uniformly random group: two passes over the same random numbers (count, then place), so
  // no destinations are stored; 32 random bits per particle (the groups' probabilities differ by < B / 2^32, and
  // the rate constant of each group follows its actual size, so the pair rates stay those of the uniform scheme).
  // Within a group the order is that of the old array; it does not matter, since pairs are drawn uniformly
  // within a group.
  const auto for_each_draw = [N, B](RandomStream& r, auto&& f) {
    for (std::size_t i = 0; i < N; i += 2) {
      const std::uint64_t u = r.next_u64();
      f(i, static_cast<std::size_t>(((u & 0xffffffffu) * B) >> 32));
      if (i + 1 < N) f(i + 1, static_cast<std::size_t>(((u >> 32) * B) >> 32));
    }
  };
  // Three passes over the same random numbers: count; place v (and the particle numbers); place w. One buffer of
  // 24 bytes per particle serves both placements.
  RandomStream count_pass = rng_, v_pass = rng_;
  for (auto& g : groups_) g.size = 0;
  for_each_draw(count_pass, [this](std::size_t, std::size_t b) { ++groups_[b].size; });
  const auto start_fill = [this, B] {
    std::size_t begin = 0;
    for (std::size_t b = 0; b < B; ++b) {
      fill_[b] = begin;
      begin += groups_[b].size;
    }
  };
  start_fill();
  for (std::size_t b = 0; b < B; ++b) {
    groups_[b].begin = fill_[b];
    groups_[b].w_max = 0;
  }
  // The rescaling rides on the same passes: v, w -> f v, f w with f from the temperature after the previous
  // re-draw (any f is exact, hard spheres being scale invariant; this one keeps T_sim of order one).
  const double f = rescale_due ? next_factor_ : 1.0;
  double sum2 = 0;
  for_each_draw(v_pass, [&](std::size_t i, std::size_t b) {
    Group& g = groups_[b];
    const std::size_t k = fill_[b]++;
    const double* vi = &v_[3 * i];
    double* vk = &buf_[3 * k];
    for (int d = 0; d < 3; ++d) vk[d] = f * vi[d];
    id_buf_[k] = id_[i];
    const double v2 = sq3(vk);
    sum2 += v2;
    g.w_max = std::max(g.w_max, v2);  // squared speed for now
  });
  v_.swap(buf_);
  id_.swap(id_buf_);
  start_fill();
  for_each_draw(rng_, [&](std::size_t i, std::size_t b) {
    const std::size_t k = fill_[b]++;
    for (int d = 0; d < 3; ++d) buf_[3 * k + d] = f * w_[3 * i + d];
  });
  w_.swap(buf_);
  // |v_i - v_j| <= 2 max over the group: a strict majorant for every pair of the group.
  for (auto& g : groups_) g.w_max = 2.0 * std::sqrt(g.w_max);
  ++regroupings_;
  const double T_sim = sum2 / (3.0 * static_cast<double>(N));
  if (!(T_sim > 0.0) || !std::isfinite(T_sim))
    throw SolverFailure(fmt::format("DSMC: translational temperature {} at tau = {}", T_sim, tau_));
  if (rescale_due) {
    S_ *= f;
    rule_ = CollisionRule(p_.material, detail::cohesion_in_engine_units(p_.cohesion, S_));
    const auto per_epoch = static_cast<std::uint64_t>(std::ceil(p_.epoch * static_cast<double>(N) / 2.0));
    next_rescale_ = collisions_ + std::max<std::uint64_t>(1, per_epoch);
  }
  next_factor_ = 1.0 / std::sqrt(T_sim);
  // Next re-draw after `regroup` collisions per particle at the present rate, (3/4) sqrt(T) per unit tau.
  tau_regroup_ = tau_ + p_.regroup * (4.0 / 3.0) * S_ / std::sqrt(T_sim);
}

void Dsmc::run_group(Group& g, double tau_end) {
  const std::size_t n = g.size;
  for (;;) {
    const double next = g.tau_seg + static_cast<double>(g.seg_k + 1) * g.dtau;
    if (!(next <= tau_end)) return;
    ++g.seg_k;
    ++candidates_;
    const std::size_t i = index(n);
    std::size_t j = index(n - 1);
    if (j >= i) ++j;
    double vmax2 = 0;
    if (!collide_pair(g.begin + i, g.begin + j, g.w_max, &vmax2)) continue;
    const double smax = 2.0 * std::sqrt(vmax2);
    if (smax > g.w_max) {  // keep the group's majorant strict: a new segment from this candidate on
      g.w_max = smax;
      set_group_rate(g, next, 1.0);
    }
  }
}

void Dsmc::run_grouped_to(double tau_stop) {
  for (;;) {
    const double t_end = std::min(tau_stop, tau_regroup_);
    // Within a re-draw interval the groups are independent gases: each is run to t_end in turn (its candidates
    // stay in the cache), which is the same process as interleaving them in time.
    for (auto& g : groups_) {
      // Bring the group into the cache in order (the hardware streams it at the memory's bandwidth); touched
      // first by random candidates, every line would be a separate miss at the memory's latency.
      for (std::size_t k = 3 * g.begin; k < 3 * (g.begin + g.size); k += 8) {
        __builtin_prefetch(&v_[k]);
        __builtin_prefetch(&w_[k]);
      }
      run_group(g, t_end);
    }
    tau_ = t_end;
    if (t_end >= tau_regroup_) {
      // The time to each group's next candidate, in candidates (in (0, 1]), carries over to the group of the
      // same index after the re-draw: the time counter loses no fraction of a candidate at a re-draw.
      std::vector<double> frac(groups_.size(), 1.0);
      for (std::size_t b = 0; b < groups_.size(); ++b) {
        const Group& g = groups_[b];
        if (std::isfinite(g.dtau))
          frac[b] = (g.tau_seg + static_cast<double>(g.seg_k + 1) * g.dtau - tau_) / g.dtau;
      }
      regroup(collisions_ >= next_rescale_);
      for (std::size_t b = 0; b < groups_.size(); ++b) set_group_rate(groups_[b], tau_, frac[b]);
    }
    if (t_end >= tau_stop) return;
  }
}

void Dsmc::run_to_tau(double tau_stop) {
  if (!(tau_stop >= tau_)) return;  // never backwards
  if (p_.pairing == DsmcPairing::grouped) return run_grouped_to(tau_stop);
  for (;;) {
    const double next = tau_seg_ + static_cast<double>(seg_k_ + 1) * dtau_;
    if (next > tau_stop) break;
    ++seg_k_;
    ++candidates_;
    tau_ = next;
    collide_candidate();
    if (collisions_ >= next_rescale_) rescale();
  }
  // The state only changes at candidates, so it is the state at tau_stop; the candidate schedule continues
  // unchanged (new segments start at candidate times only).
  tau_ = tau_stop;
}

void Dsmc::run_collisions(std::uint64_t n) {
  const std::uint64_t target = collisions_ + n;
  if (p_.pairing == DsmcPairing::grouped) {
    // The groups are in step only at common times: run in steps of the time the remaining collisions take at
    // (3/4) sqrt(T_sim) / S per particle and unit tau (T_sim <= 1 between rescalings, so steps fall short).
    while (collisions_ < target) {
      const double rest = 2.0 * static_cast<double>(target - collisions_) / static_cast<double>(p_.N);
      const double step = rest * (4.0 / 3.0) * S_;
      run_grouped_to(std::max(tau_ + step, std::nextafter(tau_, infinity)));
    }
    return;
  }
  while (collisions_ < target) {
    ++seg_k_;
    ++candidates_;
    tau_ = tau_seg_ + static_cast<double>(seg_k_) * dtau_;
    collide_candidate();
    if (collisions_ >= next_rescale_) rescale();
  }
}

double Dsmc::T_tr() const {
  return detail::mean_square_about_mean(p_.N, [this](std::size_t i) { return &v_[3 * i]; }) / (S_ * S_);
}
double Dsmc::T_rot() const {
  return inertia_ * detail::mean_square_about_mean(p_.N, [this](std::size_t i) { return &w_[3 * i]; }) / (S_ * S_);
}

Observables Dsmc::observe() const {
  const double T = T_tr(), R = T_rot();
  if (!std::isfinite(T) || !std::isfinite(R))
    throw SolverFailure(fmt::format("DSMC: non-finite temperature at tau = {}", tau_));
  return {tau_, T, R, 2.0 * static_cast<double>(collisions_) / static_cast<double>(p_.N)};
}

Snapshot Dsmc::snapshot() const {
  Snapshot s;
  s.N = p_.N;
  s.scale = S_;
  s.T_tr = T_tr();
  s.T_rot = T_rot();
  s.q = p_.material.q;
  s.seed = p_.seed;
  s.stream = p_.stream;
  s.collisions = collisions_;
  if (id_.empty()) {
    s.v = v_;
    s.w = w_;
    return s;
  }
  // Grouped pairing moves the particles in memory: rows in the particles' own numbering, as at the start.
  s.v.resize(v_.size());
  s.w.resize(w_.size());
  for (std::size_t i = 0; i < p_.N; ++i)
    for (int d = 0; d < 3; ++d) {
      s.v[3 * std::size_t{id_[i]} + d] = v_[3 * i + d];
      s.w[3 * std::size_t{id_[i]} + d] = w_[3 * i + d];
    }
  return s;
}

double Dsmc::energy() const {
  double sv = 0, sw = 0;
  for (std::size_t i = 0; i < p_.N; ++i) {
    sv += sq3(&v_[3 * i]);
    sw += sq3(&w_[3 * i]);
  }
  return 0.5 * (sv + inertia_ * sw) / (S_ * S_);
}

Vec3 Dsmc::momentum() const {
  Vec3 m = Vec3::Zero();
  for (std::size_t i = 0; i < p_.N; ++i) m += Vec3(v_[3 * i], v_[3 * i + 1], v_[3 * i + 2]);
  return m / S_;
}

namespace {

void check_tau_max(const SeriesOptions& opts) {
  if (opts.tau_max > dsmc_max_tau)
    throw InvalidParameter("tau-max", fmt::format("(0, {:g}] for DSMC", dsmc_max_tau), opts.tau_max);
}

}  // namespace

Provenance dsmc_provenance(const DsmcParams& p, const SeriesOptions& opts) {
  Provenance meta = snapshot_provenance("dsmc", dsmc_model, dsmc_method, p.material, p.cohesion);
  if (p.pairing == DsmcPairing::grouped)
    meta.set("scheme", "Bird time counter per group; particles re-drawn into random groups every regroup "
                       "collisions per particle, pairs within a group of n at rate C_n max(0,-v12.n), "
                       "C_n = 3 sqrt(pi)/(4(n-1)); strict majorant per group 2 max|v_i|; Lambert-law normals; "
                       "velocity rescaling at the first re-draw after every epoch");
  else
    meta.set("scheme", "Bird time counter; pair rate C max(0,-v12.n), C = 3 sqrt(pi)/(4(N-1)); strict majorant "
                       "w_max = 2 max|v_i|; Lambert-law normals; velocity rescaling every epoch");
  meta.set("pairing", enum_name(p.pairing));
  if (p.pairing == DsmcPairing::grouped) meta.set("group", p.group).set("regroup_collisions_per_particle", p.regroup);
  meta.set("N", p.N)
      .set("R0", p.R0)
      .set("epoch_collisions_per_particle", p.epoch)
      .set("phi_reading", dsmc_packing_fraction_note);
  return record_series(meta, opts, p.seed, p.stream,
                       "tau = nu sqrt(T_tr(0)) t, nu = (16/3) sqrt(pi/m) a^2 n0 g(a): (3/4) sqrt(T) collisions per "
                       "particle per unit tau; T_tr(0) = 1 is the Maxwellian start");
}

RunResult run_dsmc(const DsmcParams& p, const SeriesOptions& opts, const Progress& progress) {
  validate(p);
  validate(opts);
  check_tau_max(opts);
  Dsmc d(p);
  return run_protocol(d, opts, dsmc_provenance(p, opts).lines(), 0, {}, [](const Dsmc&) {}, progress);
}

std::vector<RunResult> run_dsmc_replicas(const DsmcParams& p, const SeriesOptions& opts, int replicas, int threads,
                                         const Progress& progress) {
  validate_replicas(replicas, threads);
  validate(p);
  validate(opts);
  check_tau_max(opts);
  check_run_cost(p.N, estimate_or_haff(opts.cost, p.material.eps), opts.tau_max, replicas);
  detail::check_memory("N", p.N, dsmc_bytes_per_particle, detail::concurrent_replicas(replicas, threads));
  detail::ReplicaProgress replica_progress(replicas, progress);
  return run_on_replicas<RunResult>(replicas, threads, [&](int k) {
    DsmcParams pk = p;
    pk.stream = p.stream + static_cast<std::uint64_t>(k);
    SeriesOptions o = opts;
    if (replicas > 1 && !opts.dir.empty() && !opts.snapshot_tau.empty()) o.dir = detail::make_replica_dir(opts.dir, k);
    return run_dsmc(pk, o, replica_progress.of(k));
  });
}

}  // namespace roughcool::sim
