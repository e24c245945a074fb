#pragma once
// Small pieces both engines need exactly alike (private to sim/): the temperature about the mean, packing a
// colliding pair for CollisionRule, and cohesion in the engines' scaled velocity units.
#include <cmath>
#include <cstddef>

#include "roughcool/theory/collision.hpp"

namespace roughcool::sim::detail {

/// Mean square deviation per component from the mean, (1/3N) sum_i |x_i - <x>|^2, of the 3-vectors xyz(i).
template <class Get>
double mean_square_about_mean(std::size_t N, Get&& xyz) {
  const double n = static_cast<double>(N);
  double m[3] = {0, 0, 0};
  for (std::size_t i = 0; i < N; ++i) {
    const double* x = xyz(i);
    for (int d = 0; d < 3; ++d) m[d] += x[d];
  }
  double s = 0;
  for (std::size_t i = 0; i < N; ++i) {
    const double* x = xyz(i);
    for (int d = 0; d < 3; ++d) {
      const double y = x[d] - m[d] / n;
      s += y * y;
    }
  }
  return s / (3.0 * n);
}

inline PairState pack_pair(const double* v1, const double* v2, const double* w1, const double* w2) {
  return {Vec3(v1[0], v1[1], v1[2]), Vec3(v2[0], v2[1], v2[2]), Vec3(w1[0], w1[1], w1[2]), Vec3(w2[0], w2[1], w2[2])};
}
inline void unpack_pair(const PairState& ps, double* v1, double* v2, double* w1, double* w2) {
  for (int d = 0; d < 3; ++d) {
    v1[d] = ps.v1[d];
    v2[d] = ps.v2[d];
    w1[d] = ps.w1[d];
    w2[d] = ps.w2[d];
  }
}

/// Cohesion kappa is given for physical velocities; with v_sim = S v_phys the rule needs kappa S^(6/5) (the
/// Eq. (31) term kappa |g_n|^(-1/5) must scale like |g_n|).
inline Cohesion cohesion_in_engine_units(Cohesion c, double S) {
  c.kappa *= std::pow(S, 1.2);
  return c;
}

}  // namespace roughcool::sim::detail
