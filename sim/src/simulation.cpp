// The event-driven engine. Literate description: docs/sim.md.
//
// Scheme (Lubachevsky 1991; Rapaport's cell crossings; one event per particle):
//  * every particle i carries its own clock t_i ("lazy" or delayed update: positions are advanced only when i
//    takes part in an event), a collision counter, its cell and ONE queue entry: the earlier of its best
//    predicted collision (partner j, j's counter at prediction time) and its next cell-boundary crossing;
//  * a collision event is stale if the partner's counter changed since the prediction: it is dropped and i is
//    re-predicted; i's own entry is re-predicted whenever i collides, so its own counter needs no check;
//  * after a crossing only the 9 newly adjacent cells are searched when the stored collision is still valid;
//  * every `epoch` collisions per particle all particles are synchronised; there the velocities are rescaled
//    (free cooling), invariants and the collapse criterion are checked, storage is re-sorted along a Morton
//    curve of the cells, cell lists and the queue are rebuilt in storage order, and checkpoints may be taken:
//    everything after a synchronisation point is a function of the state saved there, which is what makes
//    resumed runs bit-identical.
#include "roughcool/sim/simulation.hpp"

#include "byte_codec.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>

#include "event_queue.hpp"
#include "huge_pages.hpp"
#include "particle_math.hpp"
#include "roughcool/theory/random.hpp"

namespace roughcool::sim {

double max_lattice_phi(std::size_t N) {
  // Simple-cubic lattice of n^3 >= N sites, spacing L/n must exceed the diameter by a small margin (1e-3)
  // so that the start has no contacts: phi = N (pi/6) / L^3 with L = n (1 + 1e-3).
  std::size_t n = 1;
  while (n * n * n < N) ++n;
  const double L = static_cast<double>(n) * (1.0 + 1e-3);
  return static_cast<double>(N) * std::numbers::pi / 6.0 / (L * L * L);
}

static double box_length_of(std::size_t N, double phi) {
  return std::cbrt(static_cast<double>(N) * std::numbers::pi / (6.0 * phi));
}

void validate(const Params& p) {
  if (p.N < 2) throw InvalidParameter("N", "an integer >= 2", static_cast<double>(p.N));
  if (p.N > (std::size_t{1} << 30)) throw InvalidParameter("N", "an integer <= 2^30", static_cast<double>(p.N));
  // Below 1e-4 a free flight crosses hundreds of cells and a run takes hours for no new physics: the dilute
  // (Boltzmann) limit is what `roughcool dsmc` computes.
  const double pmax = max_lattice_phi(p.N);
  if (!(p.phi >= min_phi))
    throw InvalidParameter("phi", fmt::format("[{}, {:.6g}] (N = {}; more dilute: roughcool dsmc)", min_phi, pmax, p.N),
                           p.phi);
  if (!(p.phi <= pmax))
    throw InvalidParameter("phi", fmt::format("[{}, {:.6g}] (simple-cubic lattice start with N = {})", min_phi, pmax, p.N),
                           p.phi);
  // Searches take the nearest periodic image. Spheres in neighbouring cells are at most 2 cell widths apart per
  // dimension, less than L/2 only with at least 5 cells per side (with 3 or 4 the nearest image at prediction time
  // can be the wrong one, and collisions are missed). Cells are at least 1 wide, so the box needs side >= 5.
  if (box_length_of(p.N, p.phi) < 5.0)
    throw InvalidParameter(
        "N", fmt::format(">= {} (a box of side >= 5 diameters at phi = {})",
                         static_cast<std::uint64_t>(std::ceil(125.0 * 6.0 * p.phi / std::numbers::pi - 1e-9)), p.phi),
        static_cast<double>(p.N));
  validate(p.material);
  if (!(p.cohesion.kappa >= 0.0 && std::isfinite(p.cohesion.kappa)))
    throw InvalidParameter("cohesion", "[0, inf)", p.cohesion.kappa);
  if (!(p.tc >= 0.0 && std::isfinite(p.tc))) throw InvalidParameter("tc", "[0, inf)", p.tc);
  if (!(p.equilibration >= 0.0 && std::isfinite(p.equilibration)))
    throw InvalidParameter("equilibration", "[0, inf) collisions per particle", p.equilibration);
  if (!(p.epoch >= 1.0 && std::isfinite(p.epoch)))
    throw InvalidParameter("epoch", "[1, inf) collisions per particle", p.epoch);
  if (!(p.collapse_ratio > 1.0)) throw InvalidParameter("collapse_ratio", "(1, inf]", p.collapse_ratio);
}

double collision_nu(double phi) {
  const double n = phi * 6.0 / std::numbers::pi;  // number density, a = 1
  return 16.0 / 3.0 * std::sqrt(std::numbers::pi) * n * carnahan_starling_g(phi);
}

namespace detail {

namespace {
constexpr double inf = std::numeric_limits<double>::infinity();

// Hot per-particle data, one cache line: read for every candidate pair.
struct alignas(64) Body {
  double r[3];
  double v[3];
  double t;             // local clock: r is the position at time t
  std::uint32_t count;  // collisions so far (stale-event detection)
  std::int32_t cnext;   // next particle in the same cell (-1: end): the list walk touches only this line
};
static_assert(sizeof(Body) == 64);

// The particle's pending events: best collision and the next crossing of each pair of cell faces. After a
// crossing in dimension d the next one in d is exactly one cell width later, so no division is needed and the
// other two stay valid.
struct Slot {
  double coll_t;
  double xt[3];           // absolute times of the next face crossing per dimension (inf if v_d = 0)
  std::int32_t partner;   // -1: none
  std::uint32_t pcount;   // partner's counter at prediction
  std::int32_t cell;
  std::int32_t last = -1; // partner of the last collision (-1: none), see Probe::last
  std::int16_t cc[3];     // cell coordinates
  double cross_t() const { return std::min(xt[0], std::min(xt[1], xt[2])); }
  int cross_dim() const { return xt[0] <= xt[1] ? (xt[0] <= xt[2] ? 0 : 2) : (xt[1] <= xt[2] ? 1 : 2); }
};
static_assert(sizeof(Slot) == 56);

using detail::get;
using detail::get_vec;
using detail::put;
using detail::put_vec;
}  // namespace

class Engine {
 public:
  explicit Engine(const Params& p)
      : p_(p), elastic_(CollisionRule::elastic_smooth(p.material.q)), rule_(elastic_) {
    validate(p_);
    N_ = p_.N;
    L_ = box_length_of(N_, p_.phi);
    halfL_ = 0.5 * L_;
    // Cell width L/nc >= 1 = diameter, at least 5 cells per side (see validate()), and at most 8 cells per sphere
    // (or 5 per side): in a dilute gas (phi < pi/48) the grid would otherwise outgrow the particles (phi = 1e-6,
    // N = 500: 2.6e8 cells), while wider cells only make a search look at more empty space. At phi = 0.101 the
    // cap is never reached (4.8 cells per sphere at N = 3250).
    nc_ = static_cast<int>(std::floor(std::min(L_, std::max(5.0, std::cbrt(8.0 * static_cast<double>(N_))))));
    if (nc_ > 30000) nc_ = 30000;  // int16 cell coordinates
    cw_ = L_ / nc_;
    interior_span_ = nc_ >= 4 ? static_cast<unsigned>(nc_ - 2) : 0u;
    stride_[0] = 1;
    stride_[1] = nc_;
    stride_[2] = nc_ * nc_;
    for (int m = 0, dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) offset27_[m++] = dz * stride_[2] + dy * stride_[1] + dx;
    for (int d = 0; d < 3; ++d)
      for (int m = 0, o1 = -1; o1 <= 1; ++o1)
        for (int o2 = -1; o2 <= 1; ++o2)
          offset9_[d][m++] = o1 * stride_[slab_dims_[d][0]] + o2 * stride_[slab_dims_[d][1]];
    nu_ = collision_nu(p_.phi);
    inertia_ = p_.material.q / 4.0;
    // Collisions per particle count both partners: n collisions per particle = n N / 2 collisions.
    epoch_len_ = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(0.5 * p_.epoch * static_cast<double>(N_))));
    body_.resize(N_);
    w_.resize(N_);
    slot_.resize(N_);
    id_.resize(N_);
    candidates_.resize(N_);
    for (std::size_t i = 0; i < N_; ++i) id_[i] = static_cast<std::int32_t>(i);
    if (p_.tc > 0) tau_last_.assign(N_, -inf);
    lattice_start();
    sync_point();
  }

  // ---------------------------------------------------------------- setup
  void lattice_start() {
    std::size_t n = 1;
    while (n * n * n < N_) ++n;
    const double s = L_ / static_cast<double>(n);
    RandomStream rng(p_.seed, p_.stream);
    double vm[3] = {0, 0, 0};
    for (std::size_t i = 0; i < N_; ++i) {
      const std::size_t ix = i % n, iy = (i / n) % n, iz = i / (n * n);
      Body& b = body_[i];
      b.r[0] = (static_cast<double>(ix) + 0.5) * s;
      b.r[1] = (static_cast<double>(iy) + 0.5) * s;
      b.r[2] = (static_cast<double>(iz) + 0.5) * s;
      for (int d = 0; d < 3; ++d) {
        b.v[d] = rng.normal();
        vm[d] += b.v[d];
      }
      b.t = 0;
      b.count = 0;
      w_[i] = {0, 0, 0};  // zero spin: R(0) = 0
    }
    // Zero total momentum, then T_tr = 1 exactly.
    double sum2 = 0;
    for (auto& b : body_)
      for (int d = 0; d < 3; ++d) {
        b.v[d] -= vm[d] / static_cast<double>(N_);
        sum2 += b.v[d] * b.v[d];
      }
    const double f = std::sqrt(3.0 * static_cast<double>(N_) / sum2);
    for (auto& b : body_)
      for (double& x : b.v) x *= f;
    for (std::size_t i = 0; i < N_; ++i)
      for (int d = 0; d < 3; ++d) {
        int c = static_cast<int>(std::floor(body_[i].r[d] / cw_));
        slot_[i].cc[d] = static_cast<std::int16_t>(std::clamp(c, 0, nc_ - 1));
      }
    E_ref_ = kinetic_energy_sim();
  }

  // ---------------------------------------------------------------- geometry helpers
  int cell_index(int x, int y, int z) const { return (z * nc_ + y) * nc_ + x; }
  int cell_index(const std::int16_t cc[3]) const { return cell_index(cc[0], cc[1], cc[2]); }
  int wrap(int c) const { return c < 0 ? c + nc_ : (c >= nc_ ? c - nc_ : c); }
  double min_image(double d) const { return d > halfL_ ? d - L_ : (d < -halfL_ ? d + L_ : d); }

  // Cells are addressed as (x, row = z nc + y); c = row nc + x. No integer division on the event path.
  // Cell lists are singly linked: a cell holds 0.2 particles on average at phi = 0.1, so a removal finds its
  // predecessor at once, and an insertion writes no other particle's record.
  void cell_insert(std::int32_t i, const std::int16_t cc[3]) {
    const int c = cell_index(cc);
    slot_[i].cell = c;
    occ_[static_cast<std::size_t>(c) >> 6] |= std::uint64_t{1} << (c & 63);
    body_[i].cnext = head_[c];
    head_[c] = i;
  }
  void cell_remove(std::int32_t i) {
    const int c = slot_[i].cell;
    std::int32_t* link = &head_[c];
    while (*link != i) link = &body_[*link].cnext;
    *link = body_[i].cnext;
    if (head_[c] < 0) occ_[static_cast<std::size_t>(c) >> 6] &= ~(std::uint64_t{1} << (c & 63));
  }

  // ---------------------------------------------------------------- prediction (const)
  // Next crossing of each pair of faces of i's cell (absolute times), from i's position at t_now_.
  void predict_crossing(std::int32_t i) {
    const Body& b = body_[i];
    Slot& s = slot_[i];
    const double dt = t_now_ - b.t;
    for (int d = 0; d < 3; ++d) {
      const double v = b.v[d];
      if (v == 0) {
        s.xt[d] = inf;
        continue;
      }
      const double x = b.r[d] + v * dt;
      const double wall = (s.cc[d] + static_cast<int>(v > 0)) * cw_;
      s.xt[d] = t_now_ + std::max((wall - x) / v, 0.0);
    }
  }

  // i's position at t_now_ and velocity, computed once per search.
  // `last`: i's partner in its last collision. After a collision the pair separates or, at eps = 0, stays in
  // contact (g_n' = -eps g_n >= 0), so until one of them collides again the two cannot meet in the same image.
  // At eps = 0 round-off can leave g_n' = -1 ulp; a pair taken as approaching would then collide again at once,
  // with an impulse too small to change the velocities, forever. So i ignores `last` while they are in contact
  // (dd < 1e-6, a gap below 5e-7). If `last` has collided since, its own search, made then, holds their next
  // collision; a meeting in another periodic image starts far from contact and is predicted as usual.
  struct Probe {
    double r[3], v[3];
    std::int32_t i, last;
  };
  Probe probe(std::int32_t i) const {
    const Body& a = body_[i];
    const double ta = t_now_ - a.t;
    return {{a.r[0] + a.v[0] * ta, a.r[1] + a.v[1] * ta, a.r[2] + a.v[2] * ta}, {a.v[0], a.v[1], a.v[2]}, i,
            slot_[i].last};
  }
  // The members of up to 27 distinct cells: at most N particles, the size of the buffer.
  struct Candidates {
    std::int32_t* j;
    int n = 0;
  };

  bool occupied(int c) const { return (occ_[static_cast<std::size_t>(c) >> 6] >> (c & 63)) & 1u; }
  // Occupancy bits of cells c, c + 1, c + 2 (consecutive along x).
  std::uint32_t occupied3(int c) const {
    const std::size_t w = static_cast<std::size_t>(c) >> 6;
    const int sh = c & 63;
    std::uint64_t bits = occ_[w] >> sh;
    if (sh > 61) bits |= occ_[w + 1] << (64 - sh);
    return static_cast<std::uint32_t>(bits & 7u);
  }

  // The members of the cells base + cell[k] for the set bits k of `mask` (bit k set: cell k is occupied). One
  // loop over the occupied cells only; a second member in a cell is rare, so its test predicts well.
  void gather(std::uint32_t mask, int base, const int* cell, Candidates& out) const {
    int n = 0, cells = 0;
    for (; mask; mask &= mask - 1, ++cells)
      for (std::int32_t j = head_[base + cell[std::countr_zero(mask)]]; j >= 0; j = body_[j].cnext) out.j[n++] = j;
    out.n = n;
    stats_cells_ += static_cast<std::uint64_t>(cells);
  }

  // Best partner among the candidates, in two passes. The first computes everything but the root and keeps,
  // without branching, the pairs that approach, will touch and might beat `best`: for an approaching pair the
  // root lies in [dd / (2|bb|), dd / |bb|], so dd >= 2|bb| best rules a pair out without a square root (the
  // margin 1e-9 keeps every pair the root could accept). The second takes the roots of the few kept pairs.
  template <bool Periodic>
  void evaluate(const Probe& a, const Candidates& c, double& best_io, std::int32_t& partner_io) const {
    const Body* const body = body_.data();
    const double now = t_now_, L = L_, halfL = halfL_;
    double best = best_io;
    std::int32_t partner = partner_io;
    constexpr int chunk = 64;
    double kb[chunk], kd[chunk], kq[chunk];
    std::int32_t kj[chunk];
    for (int start = 0; start < c.n; start += chunk) {
      const int end = std::min(c.n, start + chunk);
      int kept = 0;
      const double bound = -2.0 * (1.0 + 1e-9) * best;
      for (int k = start; k < end; ++k) {
        const std::int32_t j = c.j[k];
        const Body& b = body[j];
        const double tb = now - b.t;
        double dr[3], dv[3];
        for (int d = 0; d < 3; ++d) {
          double x = a.r[d] - (b.r[d] + b.v[d] * tb);
          if constexpr (Periodic) x = x > halfL ? x - L : (x < -halfL ? x + L : x);
          dr[d] = x;
          dv[d] = a.v[d] - b.v[d];
        }
        const double bb = dr[0] * dv[0] + dr[1] * dv[1] + dr[2] * dv[2];
        const double dd = dr[0] * dr[0] + dr[1] * dr[1] + dr[2] * dr[2] - 1.0;
        const double vv = dv[0] * dv[0] + dv[1] * dv[1] + dv[2] * dv[2];
        const double disc = bb * bb - vv * dd;
        kb[kept] = bb;
        kd[kept] = dd;
        kq[kept] = disc;
        kj[kept] = j;
        kept += (bb < 0) & (disc >= 0) & (dd < bound * bb) & (j != a.i) & ((j != a.last) | (dd >= 1e-6));
      }
      stats_roots_ += static_cast<std::uint64_t>(kept);
      for (int k = 0; k < kept; ++k) {
        // the stable root; overlapping approaching pairs (dd <= 0) collide at once
        const double t = std::max(kd[k] / (std::sqrt(kq[k]) - kb[k]), 0.0);
        if (t < best) {
          best = t;
          partner = kj[k];
        }
      }
    }
    best_io = best;
    partner_io = partner;
  }

  void search(const Probe& a, std::uint32_t mask, int base, const int* cell, bool periodic, bool own_cell,
              double& best, std::int32_t& partner) const {
    Candidates c{candidates_.data()};
    gather(mask, base, cell, c);
    stats_pairs_ += static_cast<std::uint64_t>(c.n - (own_cell ? 1 : 0));
    if (periodic)
      evaluate<true>(a, c, best, partner);
    else
      evaluate<false>(a, c, best, partner);
  }

  // Cell coordinate x has a neighbour on both sides without wrapping. With nc >= 4 an interior neighbourhood spans
  // less than L/2 in every dimension, so the direct separation is the nearest image.
  bool interior(int x) const { return static_cast<unsigned>(x - 1) < interior_span_; }
  bool interior(const std::int16_t cc[3]) const { return interior(cc[0]) && interior(cc[1]) && interior(cc[2]); }

  // The list heads of the 9 rows of cells around i (interior cells only): a hint to the memory system.
  void prefetch_neighbourhood(std::int32_t i) const {
    const std::int16_t* cc = slot_[i].cc;
    if (!interior(cc)) return;
    const int c0 = cell_index(cc);
    for (int r = 0; r < 9; ++r) __builtin_prefetch(&head_[static_cast<std::size_t>(c0 + offset27_[3 * r])]);
  }

  void predict_collisions_full(std::int32_t i) {
    const std::int16_t* cc = slot_[i].cc;
    const Probe a = probe(i);
    double best = inf;
    std::int32_t partner = -1;
    if (interior(cc)) {
      // No neighbour cell wraps (82% of cells at N = 3250, more for larger boxes): fixed offsets, no images, and
      // the 27 occupancy bits come from 9 reads of three.
      const int c0 = cell_index(cc);
      std::uint32_t mask = 0;
      for (int r = 0; r < 9; ++r) mask |= occupied3(c0 + offset27_[3 * r]) << (3 * r);
      search(a, mask, c0, offset27_, false, true, best, partner);
    } else {
      int xs[3], ys[3], zs[3], cells[27], m = 0;
      for (int o = 0; o < 3; ++o) {
        xs[o] = wrap(cc[0] + o - 1);
        ys[o] = wrap(cc[1] + o - 1) * nc_;
        zs[o] = wrap(cc[2] + o - 1) * nc_ * nc_;
      }
      std::uint32_t mask = 0;
      for (int z : zs)
        for (int y : ys)
          for (int x : xs) {
            cells[m] = z + y + x;
            mask |= static_cast<std::uint32_t>(occupied(cells[m])) << m;
            ++m;
          }
      search(a, mask, 0, cells, true, true, best, partner);
    }
    set_collision(i, best, partner);
  }

  // After a crossing in dimension d, direction dir: only the slab of 9 cells ahead is new.
  void predict_collisions_slab(std::int32_t i, int d, int dir) {
    Slot& s = slot_[i];
    const Probe a = probe(i);
    const int p = slab_dims_[d][0], q = slab_dims_[d][1];
    const int ahead = s.cc[d] + dir;
    double best = s.coll_t - t_now_;
    std::int32_t partner = s.partner;
    if (ahead >= 0 && ahead < nc_ && interior(s.cc[p]) && interior(s.cc[q])) {
      const int c = cell_index(s.cc) + dir * stride_[d];
      std::uint32_t mask = 0;
      if (d == 0) {
        for (int m = 0; m < 9; ++m) mask |= static_cast<std::uint32_t>(occupied(c + offset9_[0][m])) << m;
      } else {  // q = x: the slab is three runs of three cells along x
        for (int r = 0; r < 3; ++r) mask |= occupied3(c + offset9_[d][3 * r]) << (3 * r);
      }
      search(a, mask, c, offset9_[d], false, false, best, partner);
    } else {
      int cells[9], m = 0, k[3];
      std::uint32_t mask = 0;
      k[d] = wrap(ahead);
      for (int o1 = -1; o1 <= 1; ++o1)
        for (int o2 = -1; o2 <= 1; ++o2, ++m) {
          k[p] = wrap(s.cc[p] + o1);
          k[q] = wrap(s.cc[q] + o2);
          cells[m] = cell_index(k[0], k[1], k[2]);
          mask |= static_cast<std::uint32_t>(occupied(cells[m])) << m;
        }
      search(a, mask, 0, cells, true, false, best, partner);
    }
    set_collision(i, best, partner);
  }

  void set_collision(std::int32_t i, double dt, std::int32_t partner) {
    Slot& s = slot_[i];
    s.coll_t = partner >= 0 ? t_now_ + dt : inf;
    s.partner = partner;
    s.pcount = partner >= 0 ? body_[partner].count : 0;
  }

  void schedule(std::int32_t i) { queue_.update(i, std::min(slot_[i].coll_t, slot_[i].cross_t())); }

  // ---------------------------------------------------------------- applying events (mutating)
  void move_to_now(Body& b) {
    const double dt = t_now_ - b.t;
    for (int d = 0; d < 3; ++d) b.r[d] += b.v[d] * dt;
    b.t = t_now_;
  }

  void collide(std::int32_t i, std::int32_t j) {
    Body& a = body_[i];
    Body& b = body_[j];
    move_to_now(a);
    move_to_now(b);
    Vec3 n;
    for (int d = 0; d < 3; ++d) n[d] = min_image(a.r[d] - b.r[d]);
    n.normalize();
    PairState ps = pack_pair(a.v, b.v, w_[i].data(), w_[j].data());
    const CollisionRule* rule = &rule_;
    if (!tau_last_.empty()) {
      // t_c model: a sphere that collided less than t_c ago collides elastically (eps = 1, beta = -1).
      const double tau = tau_now();
      if (tau - tau_last_[i] < p_.tc || tau - tau_last_[j] < p_.tc) {
        rule = &elastic_;
        ++tc_elastic_;
      }
      tau_last_[i] = tau_last_[j] = tau;
    }
    const CollisionOutcome out = rule->apply(ps, n, 1.0);
    unpack_pair(ps, a.v, b.v, w_[i].data(), w_[j].data());
    E_book_ += out.energy_change;
    slot_[i].last = j;
    slot_[j].last = i;
    ++a.count;
    ++b.count;
    ++collisions_;
    ++epoch_collisions_;
  }

  void cross(std::int32_t i) {
    Body& b = body_[i];
    Slot& s = slot_[i];
    move_to_now(b);
    const int d = s.cross_dim(), dir = b.v[d] > 0 ? 1 : -1;
    int c = s.cc[d] + dir;
    if (c == nc_) {
      c = 0;
      b.r[d] -= L_;
    } else if (c < 0) {
      c = nc_ - 1;
      b.r[d] += L_;
    }
    s.cc[d] = static_cast<std::int16_t>(c);
    cell_remove(i);
    cell_insert(i, s.cc);
    if (s.partner >= 0 && body_[s.partner].count != s.pcount)
      predict_collisions_full(i);
    else
      predict_collisions_slab(i, d, dir);
    s.xt[d] = t_now_ + cw_ / std::abs(b.v[d]);  // the next face in d is one cell width away
    schedule(i);
  }

  // ---------------------------------------------------------------- synchronisation points
  // Brings every particle to t_now_, restarts the engine clock at 0, rebuilds cells and queue in index order.
  void sync_point() {
    synchronise();
    rebuild();
  }
  // Moves everyone to t_now_ and restarts the engine clock at 0 (physical time is carried in tphys0_).
  void synchronise() {
    for (auto& b : body_) {
      move_to_now(b);
      b.t = 0;
    }
    tphys0_ += t_now_ * S_;
    t_now_ = 0;
    epoch_collisions_ = 0;
    at_sync_ = true;
  }

  // Storage order follows the cells along a Morton (Z-order) curve, so that the particles of a neighbourhood are
  // close in memory at every scale (rows of cells alone leave the 9 rows of a 3x3x3 block a plane apart); id_ keeps
  // the original numbering for output. Ties keep storage order, so a sorted state sorts to itself and a resumed
  // run sees the same order.
  static std::uint64_t spread_bits(std::uint64_t x) {  // 16 bits -> every third of 48
    x &= 0xffff;
    x = (x | (x << 16)) & 0x0000ff0000ffULL;
    x = (x | (x << 8)) & 0x00f00f00f00fULL;
    x = (x | (x << 4)) & 0x0c30c30c30c3ULL;
    x = (x | (x << 2)) & 0x249249249249ULL;
    return x;
  }
  static std::uint64_t morton_key(const std::int16_t cc[3]) {
    return spread_bits(static_cast<std::uint16_t>(cc[0])) | (spread_bits(static_cast<std::uint16_t>(cc[1])) << 1) |
           (spread_bits(static_cast<std::uint16_t>(cc[2])) << 2);
  }
  void sort_by_cell() {
    std::vector<std::pair<std::uint64_t, std::uint32_t>> order(N_);
    for (std::size_t i = 0; i < N_; ++i) order[i] = {morton_key(slot_[i].cc), static_cast<std::uint32_t>(i)};
    std::sort(order.begin(), order.end());
    std::vector<std::uint32_t> dest(N_);
    bool identity = true;
    for (std::size_t k = 0; k < N_; ++k) {
      dest[order[k].second] = static_cast<std::uint32_t>(k);
      identity = identity && order[k].second == k;
    }
    if (identity) return;
    order.clear();
    order.shrink_to_fit();
    std::vector<char> done(N_);
    permute(body_, dest, done);
    permute(w_, dest, done);
    permute(slot_, dest, done);
    permute(id_, dest, done);
    if (!tau_last_.empty()) permute(tau_last_, dest, done);
    for (auto& sl : slot_)
      if (sl.last >= 0) sl.last = static_cast<std::int32_t>(dest[static_cast<std::size_t>(sl.last)]);
  }
  // In place, following the cycles of dest (v[dest[i]] <- v[i]), so sorting needs no second copy of the state.
  template <class Vector>
  static void permute(Vector& v, const std::vector<std::uint32_t>& dest, std::vector<char>& done) {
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

  void rebuild() {
    sort_by_cell();
    head_.assign(static_cast<std::size_t>(nc_) * nc_ * nc_, -1);
    occ_.assign((static_cast<std::size_t>(nc_) * nc_ * nc_ + 63) / 64 + 1, 0);  // + 1: occupied3 may read past
    // Insert in reverse index order so every cell list runs in increasing index order.
    for (std::size_t k = N_; k-- > 0;) cell_insert(static_cast<std::int32_t>(k), slot_[k].cc);
    for (std::size_t i = 0; i < N_; ++i) {
      predict_collisions_full(static_cast<std::int32_t>(i));
      predict_crossing(static_cast<std::int32_t>(i));
    }
    // Bucket width: about 1.5 events per bucket near "now" (event density ~ N / mean lead time); measured
    // best among 0.7 ... 10 (docs/bench/sim.md).
    double sum = 0;
    std::size_t cnt = 0;
    for (const auto& s : slot_) {
      const double t = std::min(s.coll_t, s.cross_t());
      if (std::isfinite(t)) {
        sum += t;
        ++cnt;
      }
    }
    std::size_t nb = 1;
    while (nb < N_) nb <<= 1;
    const double mean = cnt ? sum / static_cast<double>(cnt) : 1.0;
    queue_.reset(N_, p_.queue == QueueKind::binary_heap, 0.0, 1.5 * mean / static_cast<double>(nb));
    for (std::size_t i = 0; i < N_; ++i) schedule(static_cast<std::int32_t>(i));
  }

  // Work done at each synchronisation point after `epoch` collisions per particle.
  void epoch_boundary() {
    const double t_epoch = t_now_ * S_;  // physical duration of the epoch
    const double rate_ratio =
        t_epoch > 0 ? (2.0 * static_cast<double>(epoch_collisions_) / static_cast<double>(N_)) /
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
          p_.tc > 0 ? "use a longer t_c (--tc) or a larger eps" : "use the t_c model (--tc) or a larger eps"));
    }
    if (switched_) {
      // Free cooling: hard spheres are scale invariant, so velocities and angular velocities are multiplied by s
      // whenever the energy left its reference band by a factor 4; S keeps the cumulative factor.
      const double E = kinetic_energy_sim();
      if (E > 0 && (E < 0.25 * E_ref_ || E > 4.0 * E_ref_)) rescale(std::sqrt(E_ref_ / E));
    }
    rebuild();
    T_tr_epoch_ = temperature_tr_sim() / (S_ * S_);
  }

  void rescale(double s) {
    for (std::size_t i = 0; i < N_; ++i) {
      for (double& x : body_[i].v) x *= s;
      for (double& x : w_[i]) x *= s;
    }
    S_ *= s;
    E_book_ *= s * s;
    update_rule();
  }

  void update_rule() {
    if (switched_) rule_ = CollisionRule(p_.material, cohesion_in_engine_units(p_.cohesion, S_));
  }

  void check_epoch_energy() {
    const double E = kinetic_energy_sim();
    last_energy_error_ = E > 0 ? std::abs(E - E_book_) / E : 0.0;
    E_book_ = E;
  }

  // ---------------------------------------------------------------- driving
  Simulation::Stop advance(double tau_stop, std::uint64_t max_coll) {
    std::uint64_t done = 0;
    const double t_stop = (tau_stop / nu_ - tphys0_) / S_;  // fixed until the next synchronisation point
    for (;;) {
      if (done >= max_coll) return Simulation::Stop::collisions;
      const std::int32_t i = queue_.top();
      if (i < 0 || !(queue_.key(i) <= t_stop)) return Simulation::Stop::time;
      at_sync_ = false;
      // Start fetching the records of the events likely to come next while this one is processed.
      for (const std::int32_t k : queue_.likely_next(i))
        if (k >= 0) {
          __builtin_prefetch(&slot_[k]);
          __builtin_prefetch(&body_[k]);
        }
      Slot& s = slot_[i];
      t_now_ = queue_.key(i);
      if (s.coll_t <= s.cross_t()) {
        const std::int32_t j = s.partner;
        __builtin_prefetch(&slot_[j]);  // needed after the collision; its address is known now
        __builtin_prefetch(&w_[i]);
        __builtin_prefetch(&w_[j]);
        if (body_[j].count != s.pcount) {  // stale: j collided since the prediction
          ++stats_stale_;
          predict_collisions_full(i);
          schedule(i);
          continue;
        }
        collide(i, j);
        ++done;
        prefetch_neighbourhood(j);  // its list heads arrive while i searches
        predict_collisions_full(i);
        predict_crossing(i);
        predict_collisions_full(j);
        predict_crossing(j);
        schedule(i);
        schedule(j);
        if (epoch_collisions_ >= epoch_len_) {
          epoch_boundary();
          return Simulation::Stop::epoch;
        }
      } else {
        ++stats_cross_;
        cross(i);
      }
    }
  }

  void switch_material() {
    for (auto& b : body_) move_to_now(b);
    // T_tr(0) is measured here; velocities are rescaled so that T_tr(0) = 1 defines the physical units.
    const double T = temperature_tr_sim();
    const double s = 1.0 / std::sqrt(T);
    for (std::size_t i = 0; i < N_; ++i) {
      for (double& x : body_[i].v) x *= s;
      for (double& x : w_[i]) x *= s;
    }
    S_ = 1.0;
    collisions_ = 0;
    tc_elastic_ = 0;
    switched_ = true;
    if (!tau_last_.empty()) std::fill(tau_last_.begin(), tau_last_.end(), -inf);
    update_rule();
    E_ref_ = kinetic_energy_sim();
    E_book_ = E_ref_;
    sync_point();  // positions are already at t_now_; this restarts the clocks
    tphys0_ = 0;   // tau = 0 at the switch
    T_tr_epoch_ = temperature_tr_sim();
  }

  void equilibrate() {
    const std::uint64_t target =
        static_cast<std::uint64_t>(std::llround(0.5 * p_.equilibration * static_cast<double>(N_)));
    while (collisions_ < target) {
      if (advance(inf, target - collisions_) == Simulation::Stop::time) break;  // no more events (cannot happen)
    }
    switch_material();
  }

  // ---------------------------------------------------------------- observation (const)
  double tau_now() const { return nu_ * (tphys0_ + t_now_ * S_); }

  double kinetic_energy_sim() const {
    double et = 0, er = 0;
    for (std::size_t i = 0; i < N_; ++i) {
      const auto& v = body_[i].v;
      et += v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
      er += w_[i][0] * w_[i][0] + w_[i][1] * w_[i][1] + w_[i][2] * w_[i][2];
    }
    return 0.5 * et + 0.5 * inertia_ * er;
  }

  double temperature_tr_sim() const {
    return mean_square_about_mean(N_, [this](std::size_t i) { return body_[i].v; });
  }

  Observables observe() const {
    Observables o;
    o.tau = tau_now();
    const double S2 = S_ * S_;
    o.T_tr = temperature_tr_sim() / S2;
    o.T_rot = inertia_ * mean_square_about_mean(N_, [this](std::size_t i) { return w_[i].data(); }) / S2;
    o.collisions_per_particle = 2.0 * static_cast<double>(collisions_) / static_cast<double>(N_);  // two each
    return o;
  }

  InvariantReport check_invariants() const {
    InvariantReport r;
    // Overlaps: all pairs in neighbouring cells at the current time.
    double dmin2 = inf;
    for (std::size_t i = 0; i < N_; ++i) {
      const Slot& s = slot_[i];
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int c = (wrap(s.cc[2] + dz) * nc_ + wrap(s.cc[1] + dy)) * nc_ + wrap(s.cc[0] + dx);
            for (std::int32_t j = head_[c]; j >= 0; j = body_[j].cnext) {
              if (j <= static_cast<std::int32_t>(i)) continue;
              double d2 = 0;
              for (int d = 0; d < 3; ++d) {
                const double x = min_image((body_[i].r[d] + body_[i].v[d] * (t_now_ - body_[i].t)) -
                                           (body_[j].r[d] + body_[j].v[d] * (t_now_ - body_[j].t)));
                d2 += x * x;
              }
              dmin2 = std::min(dmin2, d2);
            }
          }
    }
    r.min_distance = std::sqrt(dmin2);
    // Cell bookkeeping: every particle sits in the cell it is listed in (up to rounding at the faces).
    for (std::size_t i = 0; i < N_; ++i) {
      for (int d = 0; d < 3; ++d) {
        const double x = body_[i].r[d] + body_[i].v[d] * (t_now_ - body_[i].t);
        const double lo = slot_[i].cc[d] * cw_, hi = lo + cw_;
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
    for (const auto& b : body_)
      for (int d = 0; d < 3; ++d) P[d] += b.v[d];
    const double E = kinetic_energy_sim();
    // Momentum is conserved exactly by the rule, so a residue from rounding stays constant in physical units while
    // the gas cools: compare it with the momentum scale at the switch, sqrt(2 N E_ref) (physical units: / S).
    r.momentum = std::sqrt(P[0] * P[0] + P[1] * P[1] + P[2] * P[2]) / S_ /
                 std::sqrt(static_cast<double>(N_) * 2.0 * E_ref_);
    if (r.momentum > 1e-12) r.problems.push_back(fmt::format("total momentum {:.3g} (relative) != 0", r.momentum));
    r.energy_error = std::max(last_energy_error_, E > 0 ? std::abs(E - E_book_) / E : 0.0);
    if (r.energy_error > 1e-9)
      r.problems.push_back(fmt::format("energy bookkeeping off by {:.3g} (relative)", r.energy_error));
    return r;
  }

  // ---------------------------------------------------------------- checkpoints
  void save_state(std::string& s) const {
    if (!at_sync_) throw std::logic_error("save_state: not at a synchronisation point");
    put(s, S_);
    put(s, tphys0_);
    put(s, E_ref_);
    put(s, E_book_);
    put(s, T_tr_epoch_);
    put(s, last_energy_error_);
    put<std::uint64_t>(s, collisions_);
    put<std::uint64_t>(s, tc_elastic_);
    put<std::uint8_t>(s, switched_ ? 1 : 0);
    put_vec(s, body_);
    put_vec(s, w_);
    std::vector<std::int16_t> cc(3 * N_);
    for (std::size_t i = 0; i < N_; ++i)
      for (int d = 0; d < 3; ++d) cc[3 * i + d] = slot_[i].cc[d];
    put_vec(s, cc);
    put_vec(s, tau_last_);
    put_vec(s, id_);
    std::vector<std::int32_t> last(N_);
    for (std::size_t i = 0; i < N_; ++i) last[i] = slot_[i].last;
    put_vec(s, last);
  }

  void load_state(const std::string& s, std::size_t& pos) {
    S_ = get<double>(s, pos);
    tphys0_ = get<double>(s, pos);
    E_ref_ = get<double>(s, pos);
    E_book_ = get<double>(s, pos);
    T_tr_epoch_ = get<double>(s, pos);
    last_energy_error_ = get<double>(s, pos);
    collisions_ = get<std::uint64_t>(s, pos);
    tc_elastic_ = get<std::uint64_t>(s, pos);
    switched_ = get<std::uint8_t>(s, pos) != 0;
    get_vec(s, pos, body_, N_);
    get_vec(s, pos, w_, N_);
    std::vector<std::int16_t> cc;
    get_vec(s, pos, cc, 3 * N_);
    for (std::size_t i = 0; i < N_; ++i)
      for (int d = 0; d < 3; ++d) {
        if (cc[3 * i + d] < 0 || cc[3 * i + d] >= nc_) throw InputError("checkpoint holds an invalid cell");
        slot_[i].cc[d] = cc[3 * i + d];
      }
    get_vec(s, pos, tau_last_, p_.tc > 0 ? N_ : 0);
    get_vec(s, pos, id_, N_);
    {
      std::vector<std::int32_t> last;
      get_vec(s, pos, last, N_);
      for (std::size_t i = 0; i < N_; ++i) {
        if (last[i] < -1 || last[i] >= static_cast<std::int64_t>(N_) || last[i] == static_cast<std::int64_t>(i))
          throw InputError("checkpoint holds an invalid last partner");
        slot_[i].last = last[i];
      }
    }
    {
      std::vector<char> seen(N_, 0);
      for (auto k : id_) {
        if (k < 0 || static_cast<std::size_t>(k) >= N_ || seen[k]) throw InputError("checkpoint holds invalid ids");
        seen[k] = 1;
      }
    }
    for (const auto& b : body_)
      if (b.t != 0) throw InputError("checkpoint was not taken at a synchronisation point");
    rule_ = elastic_;
    update_rule();
    t_now_ = 0;
    epoch_collisions_ = 0;
    at_sync_ = true;
    rebuild();
  }

  std::size_t memory_bytes() const {
    return body_.capacity() * sizeof(Body) + w_.capacity() * 24 + slot_.capacity() * sizeof(Slot) +
           (id_.capacity() + head_.capacity() + candidates_.capacity()) * 4 + occ_.capacity() * 8 +
           tau_last_.capacity() * 8 +
           queue_.memory_bytes();
  }

  Params p_;
  CollisionRule elastic_, rule_;
  std::size_t N_ = 0;
  double L_ = 0, halfL_ = 0, cw_ = 1, nu_ = 1, inertia_ = 0.1;
  int nc_ = 3;
  std::uint64_t epoch_len_ = 1, epoch_collisions_ = 0, collisions_ = 0, tc_elastic_ = 0;
  double t_now_ = 0, tphys0_ = 0, S_ = 1;
  double E_ref_ = 0, E_book_ = 0, T_tr_epoch_ = 1, last_energy_error_ = 0;
  bool switched_ = false, at_sync_ = true;
  big_vector<Body> body_;
  big_vector<std::array<double, 3>> w_;
  big_vector<Slot> slot_;
  big_vector<std::int32_t> head_;
  int offset27_[27] = {};     // cell-index offsets of the 3x3x3 neighbourhood (no wrap)
  int offset9_[3][9] = {};    // of the 3x3 slab across dimension d, relative to the cell ahead
  big_vector<std::uint64_t> occ_;  // occupancy bit per cell (by cell index)
  mutable std::vector<std::int32_t> candidates_;  // scratch of the neighbour searches, N entries
  // The two dimensions spanning the slab across d, x last where possible (runs of three along x).
  static constexpr int slab_dims_[3][2] = {{2, 1}, {2, 0}, {1, 0}};
  int stride_[3] = {1, 1, 1};  // cell-index step per dimension
  unsigned interior_span_ = 0;  // nc - 2 interior coordinates 1 ... nc - 2 (none when nc < 4)
  std::vector<std::int32_t> id_;  // original particle number of each storage slot (storage is kept cell-sorted)
  std::vector<double> tau_last_;
  EventQueue queue_;
  mutable std::uint64_t stats_stale_ = 0, stats_cross_ = 0, stats_cells_ = 0, stats_pairs_ = 0, stats_roots_ = 0;
};

}  // namespace detail

// ------------------------------------------------------------------ Simulation facade
Simulation::Simulation(const Params& p) : e_(std::make_unique<detail::Engine>(p)) {}
Simulation::Simulation(std::unique_ptr<detail::Engine> e) : e_(std::move(e)) {}
Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

const Params& Simulation::params() const { return e_->p_; }
void Simulation::equilibrate() { e_->equilibrate(); }
void Simulation::switch_material() { e_->switch_material(); }
bool Simulation::switched() const { return e_->switched_; }
Simulation::Stop Simulation::advance(double tau_stop, std::uint64_t max_collisions) {
  return e_->advance(tau_stop, max_collisions);
}
void Simulation::run_to_tau(double tau_stop) {
  while (advance(tau_stop) == Stop::epoch) {
  }
}
void Simulation::run_collisions(std::uint64_t n) {
  const std::uint64_t target = collisions() + n;
  while (collisions() < target)
    if (advance(std::numeric_limits<double>::infinity(), target - collisions()) == Stop::time) break;
}
Observables Simulation::observe() const { return e_->observe(); }
double Simulation::tau() const { return e_->tau_now(); }
std::uint64_t Simulation::collisions() const { return e_->collisions_; }
std::uint64_t Simulation::tc_elastic_collisions() const { return e_->tc_elastic_; }
double Simulation::scale() const { return e_->S_; }
double Simulation::box_length() const { return e_->L_; }
double Simulation::energy() const { return e_->kinetic_energy_sim() / (e_->S_ * e_->S_); }
Vec3 Simulation::momentum() const {
  Vec3 P = Vec3::Zero();
  for (const auto& b : e_->body_) P += Vec3(b.v[0], b.v[1], b.v[2]);
  return P / e_->S_;
}
InvariantReport Simulation::check_invariants() const { return e_->check_invariants(); }
void Simulation::velocities(std::vector<double>& v, std::vector<double>& w) const {
  const std::size_t N = e_->N_;
  v.resize(3 * N);
  w.resize(3 * N);
  for (std::size_t i = 0; i < N; ++i) {
    const std::size_t k = static_cast<std::size_t>(e_->id_[i]);  // original numbering
    for (int d = 0; d < 3; ++d) {
      v[3 * k + d] = e_->body_[i].v[d];
      w[3 * k + d] = e_->w_[i][d];
    }
  }
}
Snapshot Simulation::snapshot() const {
  const Observables o = observe();
  Snapshot s;
  s.N = e_->N_;
  s.scale = e_->S_;
  s.T_tr = o.T_tr;
  s.T_rot = o.T_rot;
  s.q = e_->p_.material.q;
  s.seed = e_->p_.seed;
  s.stream = e_->p_.stream;
  s.collisions = e_->collisions_;
  velocities(s.v, s.w);
  return s;
}
void Simulation::save_state(std::string& out) const { e_->save_state(out); }
Simulation Simulation::load_state(const Params& p, const std::string& in, std::size_t& pos) {
  auto e = std::make_unique<detail::Engine>(p);
  e->load_state(in, pos);
  return Simulation(std::move(e));
}
bool Simulation::at_sync_point() const { return e_->at_sync_; }
std::size_t Simulation::memory_bytes() const { return e_->memory_bytes(); }
EngineStats Simulation::stats() const {
  return {e_->stats_stale_, e_->stats_cross_, e_->stats_cells_, e_->stats_pairs_, e_->stats_roots_};
}

}  // namespace roughcool::sim
