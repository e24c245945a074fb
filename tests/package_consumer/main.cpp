// Uses the installed headers and library: the collision rule and the HCS rates.
#include <roughcool/theory/collision.hpp>
#include <roughcool/theory/hcs_rates.hpp>
#include <roughcool/version.hpp>

#include <cmath>
#include <cstdio>

int main() {
  const roughcool::Material smooth{0.9, 0.0, 0.5, -1.0, 0.4};
  const auto r = roughcool::hcs_reduced_rates(smooth, 0.0);
  // Haff: a_T = -(1 - eps^2)/4 for smooth spheres
  const bool ok = std::abs(r.trans + 0.25 * (1 - 0.81)) < 1e-15 && r.rot == 0.0;
  std::printf("roughcool %s consumer: a_T = %.17g %s\n", roughcool::version, r.trans, ok ? "ok" : "WRONG");
  return ok ? 0 : 1;
}
