// provenance.hpp: one ordered list of fields, written as "key: value" lines and as a JSON object.
#include <catch2/catch.hpp>

#include <limits>
#include <string>

#include "roughcool/theory/provenance.hpp"
#include "roughcool/version.hpp"

using namespace roughcool;

TEST_CASE("a command's provenance starts with program, version and command, in that order") {
  const Provenance p = Provenance::for_command("cool");
  CHECK(p.lines() == std::string("program: roughcool\nversion: ") + roughcool::version + "\ncommand: cool\n");
  CHECK(p.fields().dump() ==
        std::string(R"({"program":"roughcool","version":")") + roughcool::version + R"(","command":"cool"})");
}

TEST_CASE("lines: strings as they are, numbers in their shortest round-trip form, fields in the order set") {
  Provenance p;
  p.set("model", "full").set("rtol", 1e-10).set("eps", 0.1).set("N", 3250).set("seed", nullptr);
  CHECK(p.lines("# ") == "# model: full\n# rtol: 1e-10\n# eps: 0.1\n# N: 3250\n# seed: null\n");
  p.set("eps", 0.5);  // replaced in place
  CHECK(p.lines() == "model: full\nrtol: 1e-10\neps: 0.5\nN: 3250\nseed: null\n");
}

TEST_CASE("the material is written with mu = inf as the string inf (JSON has no infinity)") {
  Material m;
  m.eps = 0.9;
  m.mu = std::numeric_limits<double>::infinity();
  m.beta0 = 0.5;
  Provenance p;
  p.material(m);
  CHECK(p.lines() == "eps: 0.9\nmu: inf\nbeta0: 0.5\nbeta_min: -1.0\nq: 0.4\n");
  CHECK(p.fields().dump() == R"({"eps":0.9,"mu":"inf","beta0":0.5,"beta_min":-1.0,"q":0.4})");
}

TEST_CASE("json_number keeps finite values and names the non-finite ones") {
  CHECK(json_number(2.5).get<double>() == 2.5);
  CHECK(json_number(-std::numeric_limits<double>::infinity()).get<std::string>() == "-inf");
  CHECK(json_number(std::numeric_limits<double>::quiet_NaN()).get<std::string>() == "nan");
}
