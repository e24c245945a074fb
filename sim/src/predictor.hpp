#pragma once
// Event prediction of the event-driven engine (private to sim/): it only reads the particle state and the cell
// grid, and returns the next collision or the next face crossings of a particle. Its own scratch buffer and work
// counters are the only things it writes.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "cell_grid.hpp"
#include "engine_state.hpp"

namespace roughcool::sim::detail {

/// A predicted collision: time from t_now and partner (-1: none).
struct Prediction {
  double dt;
  std::int32_t partner;
};

class Predictor {
 public:
  void resize(std::size_t N) { candidates_.resize(N); }

  /// Next crossing of each pair of faces of i's cell (absolute times), from i's position at t_now.
  static std::array<double, 3> crossings(const ParticleState& s, const CellGrid& g, std::int32_t i) {
    const Body& b = s.body[i];
    const Slot& sl = s.slot[i];
    const double dt = s.t_now - b.t;
    std::array<double, 3> xt;
    for (int d = 0; d < 3; ++d) {
      const double v = b.v[d];
      if (v == 0) {
        xt[d] = inf;
        continue;
      }
      const double x = b.r[d] + v * dt;
      const double wall = (sl.cc[d] + static_cast<int>(v > 0)) * g.cw;
      xt[d] = s.t_now + std::max((wall - x) / v, 0.0);
    }
    return xt;
  }

  /// Best collision of i with any sphere of the 27 cells around it. (Inlined into the engine's one out-of-line
  /// caller, where state and grid are at fixed offsets: passing them to an out-of-line search costs registers.)
  [[gnu::always_inline]] Prediction full(const ParticleState& s, const CellGrid& g, std::int32_t i) {
    const std::int16_t* cc = s.slot[i].cc;
    const Probe a = probe(s, i);
    Prediction best{inf, -1};
    if (g.interior(cc)) {
      // No neighbour cell wraps (82% of cells at N = 3250, more for larger boxes): fixed offsets, no images, and
      // the 27 occupancy bits come from 9 reads of three.
      const int c0 = g.cell_index(cc);
      std::uint32_t mask = 0;
      for (int r = 0; r < 9; ++r) mask |= g.occupied3(c0 + g.offset27[3 * r]) << (3 * r);
      search(s, g, a, mask, c0, g.offset27, false, true, best);
    } else {
      int xs[3], ys[3], zs[3], cells[27], m = 0;
      for (int o = 0; o < 3; ++o) {
        xs[o] = g.wrap(cc[0] + o - 1);
        ys[o] = g.wrap(cc[1] + o - 1) * g.nc;
        zs[o] = g.wrap(cc[2] + o - 1) * g.nc * g.nc;
      }
      std::uint32_t mask = 0;
      for (int z : zs)
        for (int y : ys)
          for (int x : xs) {
            cells[m] = z + y + x;
            mask |= static_cast<std::uint32_t>(g.occupied(cells[m])) << m;
            ++m;
          }
      search(s, g, a, mask, 0, cells, true, true, best);
    }
    return best;
  }

  /// After a crossing in dimension d, direction dir: only the slab of 9 cells ahead is new; i's stored collision
  /// is still valid and competes.
  [[gnu::always_inline]] Prediction slab(const ParticleState& s, const CellGrid& g, std::int32_t i, int d, int dir) {
    const Slot& sl = s.slot[i];
    const Probe a = probe(s, i);
    Prediction best{sl.coll_t - s.t_now, sl.partner};
    const int p = CellGrid::slab_dims[d][0], q = CellGrid::slab_dims[d][1];
    const int ahead = sl.cc[d] + dir;
    if (ahead >= 0 && ahead < g.nc && g.interior(sl.cc[p]) && g.interior(sl.cc[q])) {
      const int c = g.cell_index(sl.cc) + dir * g.stride[d];
      std::uint32_t mask = 0;
      if (d == 0) {
        for (int m = 0; m < 9; ++m) mask |= static_cast<std::uint32_t>(g.occupied(c + g.offset9[0][m])) << m;
      } else {  // q = x: the slab is three runs of three cells along x
        for (int r = 0; r < 3; ++r) mask |= g.occupied3(c + g.offset9[d][3 * r]) << (3 * r);
      }
      search(s, g, a, mask, c, g.offset9[d], false, false, best);
    } else {
      int cells[9], m = 0, k[3];
      std::uint32_t mask = 0;
      k[d] = g.wrap(ahead);
      for (int o1 = -1; o1 <= 1; ++o1)
        for (int o2 = -1; o2 <= 1; ++o2, ++m) {
          k[p] = g.wrap(sl.cc[p] + o1);
          k[q] = g.wrap(sl.cc[q] + o2);
          cells[m] = g.cell_index(k[0], k[1], k[2]);
          mask |= static_cast<std::uint32_t>(g.occupied(cells[m])) << m;
        }
      search(s, g, a, mask, 0, cells, true, false, best);
    }
    return best;
  }

  /// The list heads of the 9 rows of cells around i (interior cells only): a hint to the memory system.
  static void prefetch_neighbourhood(const ParticleState& s, const CellGrid& g, std::int32_t i) {
    const std::int16_t* cc = s.slot[i].cc;
    if (!g.interior(cc)) return;
    const int c0 = g.cell_index(cc);
    for (int r = 0; r < 9; ++r) __builtin_prefetch(&g.head[static_cast<std::size_t>(c0 + g.offset27[3 * r])]);
  }

  std::size_t memory_bytes() const { return candidates_.capacity() * 4; }
  std::uint64_t cells_scanned = 0, pair_tests = 0, roots = 0;

 private:
  // i's position at t_now and velocity, computed once per search.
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
  static Probe probe(const ParticleState& s, std::int32_t i) {
    const Body& a = s.body[i];
    const double ta = s.t_now - a.t;
    return {{a.r[0] + a.v[0] * ta, a.r[1] + a.v[1] * ta, a.r[2] + a.v[2] * ta}, {a.v[0], a.v[1], a.v[2]}, i,
            s.slot[i].last};
  }
  // The members of up to 27 distinct cells: at most N particles, the size of the buffer.
  struct Candidates {
    std::int32_t* j;
    int n = 0;
  };

  // The members of the cells base + cell[k] for the set bits k of `mask` (bit k set: cell k is occupied). One
  // loop over the occupied cells only; a second member in a cell is rare, so its test predicts well.
  void gather(const ParticleState& s, const CellGrid& g, std::uint32_t mask, int base, const int* cell,
              Candidates& out) {
    int n = 0, cells = 0;
    for (; mask; mask &= mask - 1, ++cells)
      for (std::int32_t j = g.head[base + cell[std::countr_zero(mask)]]; j >= 0; j = s.body[j].cnext) out.j[n++] = j;
    out.n = n;
    cells_scanned += static_cast<std::uint64_t>(cells);
  }

  // Best partner among the candidates, in two passes. The first computes everything but the root and keeps,
  // without branching, the pairs that approach, will touch and might beat `best`: for an approaching pair the
  // root lies in [dd / (2|bb|), dd / |bb|], so dd >= 2|bb| best rules a pair out without a square root (the
  // margin 1e-9 keeps every pair the root could accept). The second takes the roots of the few kept pairs.
  template <bool Periodic>
  void evaluate(const ParticleState& s, const CellGrid& g, const Probe& a, const Candidates& c, Prediction& io) {
    const Body* const body = s.body.data();
    const double now = s.t_now, L = g.L, halfL = g.halfL;
    double best = io.dt;
    std::int32_t partner = io.partner;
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
      roots += static_cast<std::uint64_t>(kept);
      for (int k = 0; k < kept; ++k) {
        // the stable root; overlapping approaching pairs (dd <= 0) collide at once
        const double t = std::max(kd[k] / (std::sqrt(kq[k]) - kb[k]), 0.0);
        if (t < best) {
          best = t;
          partner = kj[k];
        }
      }
    }
    io = {best, partner};
  }

  void search(const ParticleState& s, const CellGrid& g, const Probe& a, std::uint32_t mask, int base,
              const int* cell, bool periodic, bool own_cell, Prediction& best) {
    Candidates c{candidates_.data()};
    gather(s, g, mask, base, cell, c);
    pair_tests += static_cast<std::uint64_t>(c.n - (own_cell ? 1 : 0));
    if (periodic)
      evaluate<true>(s, g, a, c, best);
    else
      evaluate<false>(s, g, a, c, best);
  }

  std::vector<std::int32_t> candidates_;  // scratch of the neighbour searches, N entries
};

}  // namespace roughcool::sim::detail
