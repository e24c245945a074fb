// The event-driven engine's set-up, synchronisation points and observation; the event path is in engine.hpp.
#include "engine.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "particle_math.hpp"
#include "roughcool/theory/random.hpp"

namespace roughcool::sim::detail {

Engine::Engine(const Params& p) : p_((validate(p), p)), step_(p) {
  s_.resize(p_.N);
  grid_ = CellGrid(p_.N, box_length_of(p_.N, p_.phi));
  predictor_.resize(p_.N);
  nu_ = collision_nu(p_.phi);
  inertia_ = p_.material.q / 4.0;
  // Collisions per particle count both partners: n collisions per particle = n N / 2 collisions.
  epoch_len_ =
      std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(0.5 * p_.epoch * static_cast<double>(p_.N))));
  lattice_start();
  sync_point();
}

void Engine::lattice_start() {
  const std::size_t N = s_.N;
  std::size_t n = 1;
  while (n * n * n < N) ++n;
  const double sp = grid_.L / static_cast<double>(n);
  RandomStream rng(p_.seed, p_.stream);
  double vm[3] = {0, 0, 0};
  for (std::size_t i = 0; i < N; ++i) {
    const std::size_t ix = i % n, iy = (i / n) % n, iz = i / (n * n);
    Body& b = s_.body[i];
    b.r[0] = (static_cast<double>(ix) + 0.5) * sp;
    b.r[1] = (static_cast<double>(iy) + 0.5) * sp;
    b.r[2] = (static_cast<double>(iz) + 0.5) * sp;
    for (int d = 0; d < 3; ++d) {
      b.v[d] = rng.normal();
      vm[d] += b.v[d];
    }
    b.t = 0;
    b.count = 0;
    s_.w[i] = {0, 0, 0};  // zero spin: R(0) = 0
  }
  // Zero total momentum, then T_tr = 1 exactly.
  double sum2 = 0;
  for (auto& b : s_.body)
    for (int d = 0; d < 3; ++d) {
      b.v[d] -= vm[d] / static_cast<double>(N);
      sum2 += b.v[d] * b.v[d];
    }
  const double f = std::sqrt(3.0 * static_cast<double>(N) / sum2);
  for (auto& b : s_.body)
    for (double& x : b.v) x *= f;
  for (std::size_t i = 0; i < N; ++i)
    for (int d = 0; d < 3; ++d) s_.slot[i].cc[d] = grid_.coordinate(s_.body[i].r[d]);
  E_ref_ = s_.kinetic_energy(inertia_);
  E_book_ = E_ref_;  // the bookkeeping starts here: the epochs of the equilibration are checked as well
}

void Engine::switch_material() {
  for (auto& b : s_.body) s_.move_to_now(b);
  // T_tr(0) is measured here; velocities are rescaled so that T_tr(0) = 1 defines the physical units.
  const double T = temperature_tr_sim();
  const double f = 1.0 / std::sqrt(T);
  for (std::size_t i = 0; i < s_.N; ++i) {
    for (double& x : s_.body[i].v) x *= f;
    for (double& x : s_.w[i]) x *= f;
  }
  S_ = 1.0;
  collisions_ = 0;
  switched_ = true;
  step_.restart_tc();
  step_.set_rule(switched_, S_);
  E_ref_ = s_.kinetic_energy(inertia_);
  E_book_ = E_ref_;
  sync_point();  // positions are already at t_now; this restarts the clocks
  tphys0_ = 0;   // tau = 0 at the switch
  T_tr_epoch_ = temperature_tr_sim();
}

void Engine::equilibrate(const std::function<void()>& at_sync) {
  const std::uint64_t target =
      static_cast<std::uint64_t>(std::llround(0.5 * p_.equilibration * static_cast<double>(s_.N)));
  while (collisions_ < target) {
    const Simulation::Stop stop = advance(inf, target - collisions_);
    if (stop == Simulation::Stop::time) break;  // no more events (cannot happen)
    if (stop == Simulation::Stop::epoch && at_sync) at_sync();
  }
  switch_material();
}

double Engine::temperature_tr_sim() const {
  return mean_square_about_mean(s_.N, [this](std::size_t i) { return s_.body[i].v; });
}

Observables Engine::observe() const {
  Observables o;
  o.tau = tau_now();
  const double S2 = S_ * S_;
  o.T_tr = temperature_tr_sim() / S2;
  o.T_rot = inertia_ * mean_square_about_mean(s_.N, [this](std::size_t i) { return s_.w[i].data(); }) / S2;
  o.collisions_per_particle = 2.0 * static_cast<double>(collisions_) / static_cast<double>(s_.N);  // two each
  return o;
}

Vec3 Engine::momentum() const {
  Vec3 P = Vec3::Zero();
  for (const auto& b : s_.body) P += Vec3(b.v[0], b.v[1], b.v[2]);
  return P / S_;
}

void Engine::velocities(std::vector<double>& v, std::vector<double>& w) const {
  const std::size_t N = s_.N;
  v.resize(3 * N);
  w.resize(3 * N);
  for (std::size_t i = 0; i < N; ++i) {
    const std::size_t k = static_cast<std::size_t>(s_.id[i]);  // original numbering
    for (int d = 0; d < 3; ++d) {
      v[3 * k + d] = s_.body[i].v[d];
      w[3 * k + d] = s_.w[i][d];
    }
  }
}

void Engine::positions(std::vector<double>& r) const {
  const std::size_t N = s_.N;
  const double L = grid_.L;
  r.resize(3 * N);
  for (std::size_t i = 0; i < N; ++i) {
    const std::size_t k = static_cast<std::size_t>(s_.id[i]);
    for (int d = 0; d < 3; ++d) {
      // A lazily advanced sphere may have left the box since its last event; fold it back.
      double x = std::fmod(s_.position_now(i, d), L);
      if (x < 0) x += L;
      r[3 * k + d] = x < L ? x : 0.0;
    }
  }
}

InvariantReport Engine::check_invariants() const {
  InvariantReport r;
  const std::size_t N = s_.N;
  const int nc = grid_.nc;
  // Overlaps: all pairs in neighbouring cells at the current time.
  double dmin2 = inf;
  for (std::size_t i = 0; i < N; ++i) {
    const Slot& sl = s_.slot[i];
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int c = (grid_.wrap(sl.cc[2] + dz) * nc + grid_.wrap(sl.cc[1] + dy)) * nc + grid_.wrap(sl.cc[0] + dx);
          for (std::int32_t j = grid_.head[c]; j >= 0; j = s_.body[j].cnext) {
            if (j <= static_cast<std::int32_t>(i)) continue;
            double d2 = 0;
            for (int d = 0; d < 3; ++d) {
              const double x = grid_.min_image(s_.position_now(i, d) - s_.position_now(static_cast<std::size_t>(j), d));
              d2 += x * x;
            }
            dmin2 = std::min(dmin2, d2);
          }
        }
  }
  r.min_distance = std::sqrt(dmin2);
  // Cell bookkeeping: every particle sits in the cell it is listed in (up to rounding at the faces).
  for (std::size_t i = 0; i < N; ++i) {
    for (int d = 0; d < 3; ++d) {
      const double x = s_.position_now(i, d);
      const double lo = s_.slot[i].cc[d] * grid_.cw, hi = lo + grid_.cw;
      if (x < lo - 1e-9 || x > hi + 1e-9) {
        r.problems.push_back(fmt::format("particle {} outside its cell in dimension {}", i, d));
        break;
      }
    }
    if (r.problems.size() > 5) break;
  }
  if (r.min_distance < 1.0 - 1e-9)
    r.problems.push_back(fmt::format("overlap: smallest centre distance {:.17g} < 1", r.min_distance));
  double P[3] = {0, 0, 0};
  for (const auto& b : s_.body)
    for (int d = 0; d < 3; ++d) P[d] += b.v[d];
  const double E = s_.kinetic_energy(inertia_);
  // Momentum is conserved exactly by the rule, so a residue from rounding stays constant in physical units while
  // the gas cools: compare it with the momentum scale at the switch, sqrt(2 N E_ref) (physical units: / S).
  r.momentum = std::sqrt(P[0] * P[0] + P[1] * P[1] + P[2] * P[2]) / S_ / std::sqrt(static_cast<double>(N) * 2.0 * E_ref_);
  if (r.momentum > 1e-12) r.problems.push_back(fmt::format("total momentum {:.3g} (relative) != 0", r.momentum));
  r.energy_error = std::max(last_energy_error_, E > 0 ? std::abs(E - E_book_) / E : 0.0);
  if (r.energy_error > 1e-9)
    r.problems.push_back(fmt::format("energy bookkeeping off by {:.3g} (relative)", r.energy_error));
  return r;
}

// ------------------------------------------------------------------ synchronisation points
// Brings every particle to t_now, restarts the engine clock at 0, rebuilds cells and queue in index order.
void Engine::sync_point() {
  synchronise();
  rebuild();
}

// Moves everyone to t_now and restarts the engine clock at 0 (physical time is carried in tphys0_).
void Engine::synchronise() {
  for (auto& b : s_.body) {
    s_.move_to_now(b);
    b.t = 0;
  }
  tphys0_ += s_.t_now * S_;
  s_.t_now = 0;
  epoch_collisions_ = 0;
  at_sync_ = true;
}

namespace {
// Storage order follows the cells along a Morton (Z-order) curve, so that the particles of a neighbourhood are
// close in memory at every scale (rows of cells alone leave the 9 rows of a 3x3x3 block a plane apart); id keeps
// the original numbering for output. Ties keep storage order, so a sorted state sorts to itself and a resumed
// run sees the same order.
std::uint64_t spread_bits(std::uint64_t x) {  // 16 bits -> every third of 48
  x &= 0xffff;
  x = (x | (x << 16)) & 0x0000ff0000ffULL;
  x = (x | (x << 8)) & 0x00f00f00f00fULL;
  x = (x | (x << 4)) & 0x0c30c30c30c3ULL;
  x = (x | (x << 2)) & 0x249249249249ULL;
  return x;
}
std::uint64_t morton_key(const std::int16_t cc[3]) {
  return spread_bits(static_cast<std::uint16_t>(cc[0])) | (spread_bits(static_cast<std::uint16_t>(cc[1])) << 1) |
         (spread_bits(static_cast<std::uint16_t>(cc[2])) << 2);
}
// In place, following the cycles of dest (v[dest[i]] <- v[i]), so sorting needs no second copy of the state.
template <class Vector>
void permute(Vector& v, const std::vector<std::uint32_t>& dest, std::vector<char>& done) {
  std::fill(done.begin(), done.end(), 0);
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (done[i]) continue;
    auto x = v[i];
    std::size_t k = i;
    do {
      k = dest[k];
      std::swap(x, v[k]);
      done[k] = 1;
    } while (k != i);
  }
}
}  // namespace

void Engine::sort_by_cell() {
  const std::size_t N = s_.N;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> order(N);
  for (std::size_t i = 0; i < N; ++i) order[i] = {morton_key(s_.slot[i].cc), static_cast<std::uint32_t>(i)};
  std::sort(order.begin(), order.end());
  std::vector<std::uint32_t> dest(N);
  bool identity = true;
  for (std::size_t k = 0; k < N; ++k) {
    dest[order[k].second] = static_cast<std::uint32_t>(k);
    identity = identity && order[k].second == k;
  }
  if (identity) return;
  order.clear();
  order.shrink_to_fit();
  std::vector<char> done(N);
  permute(s_.body, dest, done);
  permute(s_.w, dest, done);
  permute(s_.slot, dest, done);
  permute(s_.id, dest, done);
  if (!step_.tau_last().empty()) permute(step_.tau_last(), dest, done);
  for (auto& sl : s_.slot)
    if (sl.last >= 0) sl.last = static_cast<std::int32_t>(dest[static_cast<std::size_t>(sl.last)]);
}

void Engine::rebuild() {
  const std::size_t N = s_.N;
  sort_by_cell();
  grid_.clear();
  // Insert in reverse index order so every cell list runs in increasing index order.
  for (std::size_t k = N; k-- > 0;) grid_.insert(s_, static_cast<std::int32_t>(k), s_.slot[k].cc);
  for (std::size_t i = 0; i < N; ++i) {
    predict_full(static_cast<std::int32_t>(i));
    set_crossings(static_cast<std::int32_t>(i));
  }
  // Bucket width: about 1.5 events per bucket near "now" (event density ~ N / mean lead time); measured
  // best among 0.7 ... 10 (docs/bench/sim.md).
  double sum = 0;
  std::size_t cnt = 0;
  for (const auto& sl : s_.slot) {
    const double t = std::min(sl.coll_t, sl.cross_t());
    if (std::isfinite(t)) {
      sum += t;
      ++cnt;
    }
  }
  std::size_t nb = 1;
  while (nb < N) nb <<= 1;
  const double mean = cnt ? sum / static_cast<double>(cnt) : 1.0;
  queue_.reset(N, p_.queue == QueueKind::binary_heap, 0.0, 1.5 * mean / static_cast<double>(nb));
  for (std::size_t i = 0; i < N; ++i) schedule(static_cast<std::int32_t>(i));
}

void Engine::rescale(double f) {
  for (std::size_t i = 0; i < s_.N; ++i) {
    for (double& x : s_.body[i].v) x *= f;
    for (double& x : s_.w[i]) x *= f;
  }
  S_ *= f;
  E_book_ *= f * f;
  step_.set_rule(switched_, S_);
}

void Engine::check_epoch_energy() {
  const double E = s_.kinetic_energy(inertia_);
  last_energy_error_ = E > 0 ? std::abs(E - E_book_) / E : 0.0;
  E_book_ = E;
}

// Work done at each synchronisation point after `epoch` collisions per particle.
void Engine::epoch_boundary() {
  const double t_epoch = s_.t_now * S_;  // physical duration of the epoch
  const double rate_ratio = t_epoch > 0 ? (2.0 * static_cast<double>(epoch_collisions_) / static_cast<double>(s_.N)) /
                                              (t_epoch * 0.75 * nu_ * std::sqrt(T_tr_epoch_))
                                        : inf;
  synchronise();  // before any rescaling: the epoch's duration is converted with the old S
  check_epoch_energy();
  if (rate_ratio > p_.collapse_ratio) {
    const std::string rate = std::isfinite(rate_ratio) ? fmt::format("at {:.3g} times Enskog's rate", rate_ratio)
                                                       : std::string("in zero time");
    throw CollapseDetected(fmt::format(
        "inelastic collapse: the collision rate diverged ({} collisions per particle {}, limit {} times "
        "Enskog's rate) at tau = {:.6g}; {}",
        p_.epoch, rate, p_.collapse_ratio, tau_now(),
        p_.tc > 0 ? fmt::format("use a longer t_c (ten times the present {:g}) or a larger eps", p_.tc)
                  : std::string("use the t_c model (t_c = 1e-4 in units of tau keeps the paper's Fig. 10 runs "
                                "going, docs/paper.md) or a larger eps")));
  }
  if (switched_) {
    // Free cooling: hard spheres are scale invariant, so velocities and angular velocities are multiplied by f
    // whenever the energy left its reference band by a factor 4; S keeps the cumulative factor.
    const double E = s_.kinetic_energy(inertia_);
    if (E > 0 && (E < 0.25 * E_ref_ || E > 4.0 * E_ref_)) rescale(std::sqrt(E_ref_ / E));
  }
  rebuild();
  T_tr_epoch_ = temperature_tr_sim() / (S_ * S_);
}

}  // namespace roughcool::sim::detail
