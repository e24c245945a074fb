// The first Sonine approximation: sonine() mirrors `roughcool sonine --json` (the stationary state),
// sonine_trajectory() the same command with a time grid (its keywords the command's options, its dict keys the
// command's JSON keys and CSV columns).
#include "common.hpp"
#include "roughcool/theory/error.hpp"
#include "roughcool/theory/sonine.hpp"

namespace roughcool::python {
namespace {

SonineOptions sonine_options(double rel_tol) {
  SonineOptions o;
  o.rel_tol = rel_tol;
  validate(o);
  return o;
}

py::dict sonine_py(double eps, double mu, double beta0, double q, double beta_min, double rel_tol) {
  const Material m = material(eps, mu, beta0, q, beta_min);
  const SonineOptions o = sonine_options(rel_tol);
  const SonineStationary s = [&] {
    py::gil_scoped_release release;
    return sonine_stationary(m, o);
  }();
  py::dict d = to_python(sonine_json(s)).cast<py::dict>();
  d["provenance"] = provenance_dict(sonine_provenance(m, o, s));
  return d;
}

py::dict sonine_trajectory_py(double eps, double mu, double beta0, double q, double beta_min, double R0,
                              const py::object& tau, const py::object& tau_min, const py::object& tau_max,
                              const py::object& points, double rel_tol) {
  const Material m = material(eps, mu, beta0, q, beta_min);
  const SonineOptions o = sonine_options(rel_tol);
  SonineStart start;
  start.r0 = R0;
  const std::vector<double> taus = output_times(tau, tau_min, tau_max, points);
  const SonineTrajectory tr = [&] {
    py::gil_scoped_release release;
    try {
      return sonine_trajectory(m, start, taus, o);
    } catch (const InvalidParameter& e) {
      // On the grid a time out of range is tau_max's, as the command says of --tau-max.
      if (e.name() == "tau" && tau.is_none() && !taus.empty() && taus.back() > 1e12)
        throw InvalidParameter("tau_max", "(tau_min, 1e12]", taus.back());
      throw;
    }
  }();
  const auto n = static_cast<py::ssize_t>(tr.points.size());
  py::array_t<double> t(n), T(n), R(n), a20(n), a02(n), a11(n);
  for (py::ssize_t i = 0; i < n; ++i) {
    const SonineTrajectoryPoint& p = tr.points[static_cast<std::size_t>(i)];
    t.mutable_data()[i] = p.tau, T.mutable_data()[i] = p.T, R.mutable_data()[i] = p.R;
    a20.mutable_data()[i] = p.a.a20, a02.mutable_data()[i] = p.a.a02, a11.mutable_data()[i] = p.a.a11;
  }
  py::dict d;
  d["tau"] = t;
  d["T"] = T;
  d["R"] = R;
  d["a20"] = a20;
  d["a02"] = a02;
  d["a11"] = a11;
  d["closure"] = closure_text(tr);
  d["breakdown_tau"] = optional(tr.breakdown_tau);
  d["provenance"] = provenance_dict(sonine_provenance(m, o, start, tr));
  return d;
}

constexpr const char* sonine_doc = R"(Stationary state of the first Sonine approximation of the homogeneous cooling state (docs/sonine.md).

The ratio theta = T_rot/T_tr and the fourth cumulants a20, a02, a11 of the velocity and spin distributions, with
collisional moments by quadrature over the Walton rule (Coulomb friction, the floor beta_min, or constant beta0 at
mu = inf); all products of cumulants dropped. rel_tol: relative tolerance of the impact-angle quadrature, in
[1e-14, 1e-2]. q in [1e-3, 2/3].

Returns a dict like `roughcool sonine --json`: theta, a20, a02, a11 (None where no stationary state exists or there
is no spin, with the reason in reason), closure_breaks (True where no stable stationary state exists or a cumulant
is beyond 1 in modulus) with closure_reason, gaussian_theta (the two-temperature Maxwellian theory's theta),
unstable_theta (an unstable stationary theta, if any), cooling_rate (-d ln T/ds, s = int sqrt(T) dtau),
growth_rate (largest real part of the eigenvalues of the linearised flow, < 0: the state attracts), provenance.)";

constexpr const char* trajectory_doc = R"(Trajectory of the first Sonine approximation from T(0) = 1, R(0) = R0 with Gaussian statistics (docs/sonine.md).

R0: R(0)/T(0), in (0, 1e6]; the cumulants start at 0. Output times: tau (strictly increasing, in [0, 1e12]), or the
log-spaced grid tau_min .. tau_max with points values (default 1e-3 .. 1e6, 61 points), not both. rel_tol as in
sonine(). Products of cumulants are kept as the moment algebra gives them; the ODE is CVODE BDF at rtol 1e-10.

Returns a dict with the columns of `roughcool sonine --tau-max ...`: arrays tau, T, R, a20, a02, a11 (T, R in units
of T_tr(0)); closure ('holds', or why it broke: integration stops after the first output time at which a cumulant
left [-1, 1]) and breakdown_tau (that time, or None), provenance.)";

}  // namespace

void bind_sonine(py::module_& m) {
  m.def("sonine", &sonine_py, py::kw_only(), ROUGHCOOL_MATERIAL_ARGS, py::arg("rel_tol") = SonineOptions{}.rel_tol,
        sonine_doc);
  m.def("sonine_trajectory", &sonine_trajectory_py, py::kw_only(), ROUGHCOOL_MATERIAL_ARGS,
        py::arg("R0") = SonineStart{}.r0, py::arg("tau") = py::none(), py::arg("tau_min") = py::none(),
        py::arg("tau_max") = py::none(), py::arg("points") = py::none(),
        py::arg("rel_tol") = SonineOptions{}.rel_tol, trajectory_doc);
}

}  // namespace roughcool::python
