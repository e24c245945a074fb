#include "roughcool/theory/material.hpp"

#include "roughcool/theory/error.hpp"

namespace roughcool {

void validate(const Material& m) {
  // Written as !(in range) so that NaN is rejected too.
  if (!(m.eps >= 0.0 && m.eps <= 1.0)) throw InvalidParameter("eps", "[0, 1]", m.eps);
  if (!(m.mu >= 0.0)) throw InvalidParameter("mu", "[0, inf]", m.mu);
  if (!(m.beta0 > -1.0 && m.beta0 <= 1.0)) throw InvalidParameter("beta0", "(-1, 1]", m.beta0);
  // Below 1e-12 the ratio R/(qT) and the zeros x = sqrt(1 + k/q) leave the range the phase solvers resolve (their
  // brackets failed by 1e-150), and no sphere has so little moment of inertia.
  if (!(m.q >= min_q && m.q <= 2.0 / 3.0)) throw InvalidParameter("q", "[1e-12, 2/3]", m.q);
  if (!(m.beta_min >= -1.0 && m.beta_min <= m.beta0))
    throw InvalidParameter("beta_min", "[-1, beta0]", m.beta_min);
}

}  // namespace roughcool
