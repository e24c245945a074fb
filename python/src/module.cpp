// The extension module roughcool._core: conversions shared by the bindings and the mapping of the library's
// errors to Python exceptions.
#include <fmt/format.h>

#include <cmath>
#include <map>

#include "common.hpp"
#include "roughcool/theory/cooling.hpp"
#include "roughcool/theory/error.hpp"
#include "roughcool/version.hpp"

namespace roughcool::python {

Material material(double eps, double mu, double beta0, double q, double beta_min) {
  const Material m{eps, mu, beta0, beta_min, q};
  validate(m);
  return m;
}

py::object to_python(const nlohmann::ordered_json& j) {
  using T = nlohmann::ordered_json::value_t;
  switch (j.type()) {
    case T::null: return py::none();
    case T::boolean: return py::bool_(j.get<bool>());
    case T::number_integer: return py::int_(j.get<std::int64_t>());
    case T::number_unsigned: return py::int_(j.get<std::uint64_t>());
    case T::number_float: return py::float_(j.get<double>());
    case T::string: return py::str(j.get_ref<const std::string&>());
    case T::array: {
      py::list l;
      for (const auto& x : j) l.append(to_python(x));
      return l;
    }
    case T::object: {
      py::dict d;
      for (const auto& [k, v] : j.items()) d[py::str(k)] = to_python(v);
      return d;
    }
    default: return py::none();
  }
}

py::dict provenance_dict(const Provenance& p) {
  py::dict d;
  for (const auto& [k, v] : p.fields().items()) {
    d[py::str(k)] = to_python(v);
    if (k == "command") d["interface"] = "python";
  }
  return d;
}

py::array_t<double> to_array(const std::vector<double>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

std::vector<double> to_vector(const py::handle& values) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(values);
  if (!a) throw py::type_error("expected a number or a sequence of numbers");
  return {a.data(), a.data() + a.size()};
}

std::vector<double> output_times(const py::object& tau, const py::object& tau_min, const py::object& tau_max,
                                 const py::object& points) {
  if (!tau.is_none()) {
    // The explicit times and the grid are two ways of giving the same thing: both at once is refused.
    const std::pair<const char*, const py::object*> grid[] = {{"tau_min", &tau_min}, {"tau_max", &tau_max},
                                                              {"points", &points}};
    for (const auto& [name, value] : grid)
      if (!value->is_none())
        throw InputError(fmt::format("tau and {} are two ways of giving the output times: give one", name));
    return to_vector(tau);
  }
  const double lo = tau_min.is_none() ? default_tau_min : tau_min.cast<double>();
  const double hi = tau_max.is_none() ? default_tau_max : tau_max.cast<double>();
  const int n = points.is_none()
                    ? default_points
                    : static_cast<int>(count_arg("points", points, 2, static_cast<double>(max_output_times)));
  return log_spaced(lo, hi, n);
}

namespace {

// The integer value of `value` (an int, a numpy integer or an integral float), as its text if it is not one.
bool integral_value(const py::handle& value, double& x, std::string& text) {
  text = py::str(value).cast<std::string>();
  if (py::isinstance<py::bool_>(value)) return false;
  if (PyIndex_Check(value.ptr())) {
    const py::int_ i = py::reinterpret_steal<py::int_>(PyNumber_Index(value.ptr()));
    x = i.cast<double>();  // exact enough for range checks; the value itself is re-read below
    return true;
  }
  if (PyFloat_Check(value.ptr())) {
    x = value.cast<double>();
    return std::isfinite(x) && x == std::floor(x);
  }
  return false;
}

}  // namespace

std::uint64_t count_arg(const std::string& name, const py::handle& value, double lo, double hi) {
  double x = 0;
  std::string text;
  const std::string range = hi == 1073741824.0 ? fmt::format("[{}, 2^30]", lo) : fmt::format("[{}, {:.0f}]", lo, hi);
  if (!integral_value(value, x, text) || !(x >= lo && x <= hi))
    throw InvalidParameter(name, "an integer in " + range, text);
  return static_cast<std::uint64_t>(x);
}

std::uint64_t seed_arg(const std::string& name, const py::handle& value) {
  const std::string text = py::str(value).cast<std::string>();
  if (PyIndex_Check(value.ptr()) && !py::isinstance<py::bool_>(value)) {
    const py::int_ i = py::reinterpret_steal<py::int_>(PyNumber_Index(value.ptr()));
    if (i >= py::int_(0) && i < py::int_(1).attr("__lshift__")(64)) return i.cast<std::uint64_t>();
  } else if (PyFloat_Check(value.ptr())) {
    const double x = value.cast<double>();
    if (x >= 0 && x <= 9007199254740992.0 && x == std::floor(x)) return static_cast<std::uint64_t>(x);
  }
  throw InvalidParameter(name, "an integer in [0, 2^64 - 1]", text);
}

namespace {

// The keyword that sets a library parameter: its name with '-' written '_', or the keyword of another name.
std::string keyword_of(const std::string& name) {
  static const std::map<std::string, std::string> renamed{
      {"fixed_step", "rk4_step"}, {"histogram_bins", "bins"}, {"t_c", "tc"}, {"r0", "R0"}};
  const auto it = renamed.find(name);
  std::string k = it != renamed.end() ? it->second : name;
  std::replace(k.begin(), k.end(), '-', '_');
  return k;
}

// The library's message with the parameter named by its Python keyword.
std::string python_message(const InvalidParameter& e) {
  std::string what = e.what();
  const std::string k = keyword_of(e.name());
  if (k != e.name() && what.rfind(e.name() + " = ", 0) == 0) what.replace(0, e.name().size(), k);
  return what;
}

}  // namespace

}  // namespace roughcool::python

PYBIND11_MODULE(_core, m) {
  namespace py = pybind11;
  namespace rp = roughcool::python;
  m.doc() = "roughcool: kinetic theory and simulation of freely cooling granular gases of rough spheres";
  m.attr("__version__") = roughcool::version;
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const roughcool::InvalidParameter& e) {
      PyErr_SetString(PyExc_ValueError, rp::python_message(e).c_str());
    } catch (const roughcool::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const roughcool::SolverFailure& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });
  rp::bind_theory(m);
  rp::bind_sim(m);
  rp::bind_tail(m);
  rp::bind_sonine(m);
}
