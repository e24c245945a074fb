// enum_names.hpp: every enum table names each value once, parse inverts the name, and the names agree with the
// to_string functions the libraries had before the tables (written separately, as switch statements).
#include <catch2/catch.hpp>

#include <set>
#include <string>

#include "roughcool/theory/asymptotic.hpp"
#include "roughcool/theory/cooling.hpp"
#include "roughcool/theory/enum_names.hpp"
#include "roughcool/theory/hcs_rates.hpp"
#include "roughcool/theory/integrators.hpp"
#include "roughcool/theory/phase_boundary.hpp"

using namespace roughcool;

namespace {

template <class E>
void check_table() {
  std::set<std::string_view> names;
  for (const auto& entry : EnumNames<E>::table) {
    INFO(entry.name);
    CHECK(names.insert(entry.name).second);  // each name once
    CHECK(enum_name(entry.value) == entry.name);
    REQUIRE(parse_enum<E>(entry.name).has_value());
    CHECK(*parse_enum<E>(entry.name) == entry.value);
  }
  CHECK(enum_names<E>().size() == EnumNames<E>::table.size());
  CHECK_FALSE(parse_enum<E>("no-such-name").has_value());
  CHECK_FALSE(parse_enum<E>("").has_value());
}

}  // namespace

TEST_CASE("every enum table names each value once and parse inverts it") {
  check_table<CoolingModel>();
  check_table<OdeMethod>();
  check_table<Stability>();
  check_table<Phase>();
  check_table<ContinuationParameter>();
  check_table<ContinuationEnd>();
  check_table<RateMethod>();
}

TEST_CASE("the tables agree with the libraries' to_string") {
  for (const auto m : {CoolingModel::full, CoolingModel::small_mu, CoolingModel::smooth, CoolingModel::automatic})
    CHECK(enum_name(m) == to_string(m));
  for (const auto m : all_ode_methods) {
    CHECK(enum_name(m) == to_string(m));
    CHECK(parse_enum<OdeMethod>(to_string(m)) == parse_ode_method(to_string(m)));
  }
  CHECK(enum_names<OdeMethod>().size() == all_ode_methods.size());
  for (const auto s : {Stability::stable, Stability::unstable, Stability::marginal}) CHECK(enum_name(s) == to_string(s));
  for (const auto p : {Phase::rough, Phase::intermediate, Phase::smooth}) CHECK(enum_name(p) == to_string(p));
  for (const auto e : {ContinuationEnd::reached_end, ContinuationEnd::approached_mu2, ContinuationEnd::step_underflow,
                       ContinuationEnd::too_many_points})
    CHECK(enum_name(e) == to_string(e));
}

TEST_CASE("a name outside the table is an InvalidParameter that lists every allowed name") {
  CHECK(enum_choices<CoolingModel>() == "full, small-mu, smooth or auto");
  CHECK(enum_choices<ContinuationParameter>() == "eps or beta0");
  try {
    parse_enum_or_throw<OdeMethod>("euler");
    FAIL("no exception");
  } catch (const InvalidParameter& e) {
    CHECK(e.name() == "method");
    CHECK(std::string(e.what()) == "method = euler is out of range: allowed cvode-bdf, cvode-adams, gsl-rk8pd, "
                                   "gsl-msbdf or rk4");
  }
  CHECK(parse_enum_or_throw<Phase>("smooth") == Phase::smooth);
}
