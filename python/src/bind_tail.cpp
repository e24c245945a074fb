// The tagged-spinner theory: tail() mirrors `roughcool tail --json` (its keywords the command's options, its dict
// keys those of the command's JSON), tagged_spin_rates() the drift and spread of one spin, vectorised.
#include <cmath>
#include <optional>

#include "common.hpp"
#include "roughcool/theory/error.hpp"
#include "roughcool/theory/tagged_spinner.hpp"

namespace roughcool::python {
namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

py::dict tail_py(double eps, double mu, double beta0, double q, double beta_min, const py::object& n_in,
                 const py::object& spin_in) {
  const Material m = material(eps, mu, beta0, q, beta_min);
  TailOptions o;
  if (!n_in.is_none()) o.sizes = to_vector(n_in);
  if (!spin_in.is_none()) o.spins = to_vector(spin_in);
  const TailTheory t = [&] {
    py::gil_scoped_release release;
    return tail_theory(m, o);
  }();
  Provenance meta = Provenance::for_command("tail");
  meta.material(m)
      .set("model", "one tagged sphere in a Gaussian HCS bath, Walton rule (docs/tail.md); bath from Eq. (18) "
                    "started at T = 1, R = 0")
      .set("method", "drift and spread by Gauss-Legendre quadrature over impact geometry and relative velocity; "
                     "threshold by TOMS 748; kept spins by quadrature of the mean-square flow")
      .set("quadratures", t.quadratures)
      .set("seed", nullptr);
  const bool has_bulk = t.T0 > 0;
  py::dict d;
  d["escapes"] = t.escapes ? py::object(py::bool_(*t.escapes)) : py::object(py::none());
  d["reason"] = reason(t.reason);
  d["threshold"] = optional(t.threshold);
  d["escape_fraction"] = t.threshold ? py::object(py::float_(t.escape_fraction)) : py::object(py::none());
  d["crossover_time"] = optional(t.crossover_tau);
  d["crossover_reason"] = reason(t.crossover_reason);
  d["energy_share"] = optional(t.energy_share0);
  if (has_bulk) {
    py::dict h;
    h["k"] = t.k, h["a_T"] = t.a_T, h["tau0"] = t.tau0, h["T0"] = t.T0, h["rms_spin0"] = t.rms_spin0;
    d["hcs"] = h;
  } else {
    d["hcs"] = py::none();
  }
  py::dict ls;
  ls["offset"] = t.limit.offset, ls["slope"] = t.limit.slope, ls["spread_slope"] = t.limit.spread_slope;
  ls["growth"] = has_bulk ? py::object(py::float_(t.growth)) : py::object(py::none());
  d["large_spin"] = ls;
  py::list samples, spinners;
  if (t.threshold)
    for (const SampleCrossover& s : t.samples) {
      py::dict e;
      e["n"] = s.size, e["expected_escapees"] = s.expected_escapees, e["p_any"] = s.p_any;
      e["crossover_time"] = optional(s.crossover_tau);
      e["reason"] = reason(s.reason);
      samples.append(e);
    }
  for (const SpinnerAsymptote& s : t.spinners) {
    py::dict e;
    e["spin"] = s.spin;
    e["final_spin"] = optional(s.final_spin);
    e["reason"] = reason(s.reason);
    spinners.append(e);
  }
  d["samples"] = samples;
  d["spinners"] = spinners;
  d["provenance"] = provenance_dict(meta);
  return d;
}

py::dict tagged_spin_rates_py(const py::object& T_in, const py::object& R_in, const py::object& spin_in, double eps,
                              double mu, double beta0, double q, double beta_min) {
  const Material m = material(eps, mu, beta0, q, beta_min);
  const py::module_ np = py::module_::import("numpy");
  const py::tuple b = np.attr("broadcast_arrays")(np.attr("asarray")(T_in, "float64"),
                                                  np.attr("asarray")(R_in, "float64"),
                                                  np.attr("asarray")(spin_in, "float64"));
  const Array T = Array::ensure(b[0]), R = Array::ensure(b[1]), s = Array::ensure(b[2]);
  const bool scalar = T.ndim() == 0;
  const std::vector<py::ssize_t> shape(T.shape(), T.shape() + T.ndim());
  Array drift(shape), spread(shape), energy(shape);
  const double *t = T.data(), *r = R.data(), *w = s.data();
  {
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < T.size(); ++i) {
      const SpinRates x = tagged_spin_rates(m, t[i], r[i], w[i]);
      drift.mutable_data()[i] = x.drift, spread.mutable_data()[i] = x.spread, energy.mutable_data()[i] = x.energy;
    }
  }
  const auto out = [scalar](const Array& a) { return scalar ? py::object(py::float_(a.data()[0])) : py::object(a); };
  Provenance meta = Provenance::for_command("tail");
  meta.material(m)
      .set("model", "one tagged sphere in a Gaussian bath (T, R), Walton rule (docs/tail.md)")
      .set("method", "Gauss-Legendre quadrature over impact geometry and relative velocity")
      .set("units", "T = T_tr/T_tr(0), R = T_rot/T_tr(0), spin in sqrt(T_tr(0)/m)/a, tau = nu sqrt(T_tr(0)) t")
      .set("seed", nullptr);
  py::dict d;
  d["drift"] = out(drift);
  d["spread"] = out(spread);
  d["energy"] = out(energy);
  d["provenance"] = provenance_dict(meta);
  return d;
}

constexpr const char* tail_doc = R"(Fast spinners under Coulomb friction: the tagged-spinner theory (docs/tail.md).

One sphere with a large spin in the Gaussian homogeneous cooling state, collided by the Walton rule: whether spins
above a threshold escape the bulk and keep a finite spin, the share of a Maxwellian above it, the spin each of
`spin` keeps, and the time at which the escaped rotational energy equals the bulk's, for an infinite sample and
for samples of each of `n` spheres.

n: sample sizes N (each in [1, 1e15]; default 1e4, 1e5, 1e6, 1e7, 1e8). spin: spins at the start of the HCS in
units of the bulk rms spin (each in [0, 1e6]).

Returns a dict like `roughcool tail --json`: escapes (True, False, or None with a reason where the question has no
answer: mu = 0 without a floor, a bulk without a stationary ratio), reason, threshold (units of the bulk rms spin,
or None), escape_fraction (share of the Maxwellian at tau0 above the threshold), crossover_time (tau, infinite
sample) with crossover_reason, energy_share (escaped rotational energy kept for tau -> inf over the bulk's at
tau0), hcs (k = R/T of the bulk, a_T with dT/dtau = a_T T^{3/2}, tau0 and T0 where the HCS is reached from T = 1,
R = 0, rms_spin0), large_spin (offset, slope, spread_slope of the fast-spin limit; growth kappa, > 0: escape),
samples (per N: n, expected_escapees, p_any, crossover_time, reason), spinners (per spin: spin, final_spin or None,
reason), provenance. Times in tau = nu sqrt(T_tr(0)) t, temperatures in units of T_tr(0).)";

constexpr const char* rates_doc = R"(Drift and spread of the spin of one tagged sphere in a Gaussian bath (docs/tail.md, Sec. 1).

T (0, 1e200], R [0, 1e200]: the bath's translational and rotational temperatures in units of T_tr(0); spin: the
magnitude s of the tagged sphere's angular velocity, in [0, 1e150], in sqrt(T_tr(0)/m)/a. Arrays broadcast.
Returns a dict of arrays (floats for numbers in): drift = d<omega . omega_hat>/dtau (negative: spin is lost),
spread = d<|Delta omega|^2>/dtau, energy = d<|omega|^2>/dtau = 2 s drift + spread; provenance.)";

}  // namespace

void bind_tail(py::module_& m) {
  m.def("tail", &tail_py, py::kw_only(), ROUGHCOOL_MATERIAL_ARGS, py::arg("n") = py::none(),
        py::arg("spin") = py::none(), tail_doc);
  m.def("tagged_spin_rates", &tagged_spin_rates_py, py::arg("T"), py::arg("R"), py::arg("spin"), py::kw_only(),
        ROUGHCOOL_MATERIAL_ARGS, rates_doc);
}

}  // namespace roughcool::python
