#pragma once
// The event-driven engine's particle state (private to sim/): hot per-particle records laid out for the
// neighbour searches, the engine clock, and the original numbering of the cell-sorted storage.
#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "huge_pages.hpp"

namespace roughcool::sim::detail {

inline constexpr double inf = std::numeric_limits<double>::infinity();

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
  std::int32_t last = -1; // partner of the last collision (-1: none), see Probe in predictor.hpp
  std::int16_t cc[3];     // cell coordinates
  double cross_t() const { return std::min(xt[0], std::min(xt[1], xt[2])); }
  int cross_dim() const { return xt[0] <= xt[1] ? (xt[0] <= xt[2] ? 0 : 2) : (xt[1] <= xt[2] ? 1 : 2); }
};
static_assert(sizeof(Slot) == 56);

/// Positions, velocities, spins and pending events of N spheres, in engine units, with the engine clock t_now.
/// Every particle carries its own clock (Body::t): positions are advanced only when it takes part in an event.
struct ParticleState {
  std::size_t N = 0;
  double t_now = 0;
  big_vector<Body> body;
  big_vector<std::array<double, 3>> w;
  big_vector<Slot> slot;
  std::vector<std::int32_t> id;  // original particle number of each storage slot (storage is kept cell-sorted)

  void resize(std::size_t n) {
    N = n;
    body.resize(n);
    w.resize(n);
    slot.resize(n);
    id.resize(n);
    for (std::size_t i = 0; i < n; ++i) id[i] = static_cast<std::int32_t>(i);
  }
  void move_to_now(Body& b) const {
    const double dt = t_now - b.t;
    for (int d = 0; d < 3; ++d) b.r[d] += b.v[d] * dt;
    b.t = t_now;
  }
  /// Position of i in dimension d at t_now.
  double position_now(std::size_t i, int d) const { return body[i].r[d] + body[i].v[d] * (t_now - body[i].t); }
  /// Kinetic energy (translational + rotational, engine units) for moment of inertia `inertia` (m = 1).
  double kinetic_energy(double inertia) const {
    double et = 0, er = 0;
    for (std::size_t i = 0; i < N; ++i) {
      const auto& v = body[i].v;
      et += v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
      er += w[i][0] * w[i][0] + w[i][1] * w[i][1] + w[i][2] * w[i][2];
    }
    return 0.5 * et + 0.5 * inertia * er;
  }
  std::size_t memory_bytes() const {
    return body.capacity() * sizeof(Body) + w.capacity() * 24 + slot.capacity() * sizeof(Slot) + id.capacity() * 4;
  }
};

}  // namespace roughcool::sim::detail
