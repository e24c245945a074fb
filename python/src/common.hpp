#pragma once
// Shared by the binding files: keyword arguments of a material, conversions to Python objects, integer arguments
// checked like the command line's options.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "roughcool/theory/enum_names.hpp"
#include "roughcool/theory/material.hpp"
#include "roughcool/theory/provenance.hpp"

namespace roughcool::python {

namespace py = pybind11;

/// The material keywords of every function, with the library's defaults (the paper's Fig. 2 material).
#define ROUGHCOOL_MATERIAL_ARGS                                                                        \
  py::arg("eps") = ::roughcool::Material{}.eps, py::arg("mu") = ::roughcool::Material{}.mu,          \
  py::arg("beta0") = ::roughcool::Material{}.beta0, py::arg("q") = ::roughcool::Material{}.q,        \
  py::arg("beta_min") = ::roughcool::Material{}.beta_min

/// The material of the keywords, validated (InvalidParameter naming the first one out of range).
Material material(double eps, double mu, double beta0, double q, double beta_min);

/// A JSON value as the Python object json.loads would make of it (dicts keep their order).
py::object to_python(const nlohmann::ordered_json& j);
/// The provenance fields as a dict, with "interface": "python" added after the command.
py::dict provenance_dict(const Provenance& p);

/// A quantity that may not exist: a float, or None.
inline py::object optional(const std::optional<double>& x) {
  return x ? py::object(py::float_(*x)) : py::object(py::none());
}
/// Why a quantity does not exist: the text, or None when it does.
inline py::object reason(const std::string& why) {
  return why.empty() ? py::object(py::none()) : py::object(py::str(why));
}

py::array_t<double> to_array(const std::vector<double>& v);
/// A sequence or array of floats (or one float) as a vector.
std::vector<double> to_vector(const py::handle& values);

/// The output times of `roughcool cool` and `roughcool sonine` without explicit times: log-spaced from 1e-3 to 1e6,
/// 61 points.
inline constexpr double default_tau_min = 1e-3, default_tau_max = 1e6;
inline constexpr int default_points = 61;
/// The output times of a keyword call: `tau` (a sequence), or the log-spaced grid tau_min .. tau_max with `points`
/// values (each None: its default), not both (InputError).
std::vector<double> output_times(const py::object& tau, const py::object& tau_min, const py::object& tau_max,
                                 const py::object& points);

/// An integer argument in [lo, hi]; an integral float (1e6) is accepted. InvalidParameter naming `name` otherwise.
std::uint64_t count_arg(const std::string& name, const py::handle& value, double lo, double hi);
/// A seed: an integer in [0, 2^64 - 1].
std::uint64_t seed_arg(const std::string& name, const py::handle& value);

/// A name of the enum's table, or InvalidParameter naming `name` with every allowed name.
template <NamedEnum E>
E enum_arg(const std::string& name, const std::string& text) {
  if (const auto v = parse_enum<E>(text)) return *v;
  throw InvalidParameter(name, enum_choices<E>(), text);
}

void bind_theory(py::module_& m);
void bind_sim(py::module_& m);
void bind_tail(py::module_& m);
void bind_sonine(py::module_& m);

}  // namespace roughcool::python
