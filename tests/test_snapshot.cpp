// Snapshot format: round trip and detection of corruption.
#include "roughcool/sim/snapshot.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "roughcool/theory/error.hpp"

using namespace roughcool;
using namespace roughcool::sim;

TEST_CASE("snapshot: round trip, magic, checksum and truncation") {
  Snapshot s;
  s.N = 5;
  s.tau = 12.5;
  s.scale = 3.0;
  s.T_tr = 0.25;
  s.T_rot = 0.125;
  s.seed = 77;
  s.stream = 2;
  s.collisions = 1234;
  for (int i = 0; i < 15; ++i) {
    s.v.push_back(0.1 * i);
    s.w.push_back(-0.3 * i);
  }
  const std::string f = (std::filesystem::temp_directory_path() / "roughcool_test_snapshot.bin").string();
  write_snapshot(f, s);
  CHECK(std::filesystem::file_size(f) == 96 + 48 * 5);  // the documented layout
  const Snapshot r = read_snapshot(f);
  CHECK(r.N == 5);
  CHECK(r.tau == 12.5);
  CHECK(r.scale == 3.0);
  CHECK(r.seed == 77);
  CHECK(r.stream == 2);
  CHECK(r.collisions == 1234);
  CHECK(r.v == s.v);
  CHECK(r.w == s.w);
  CHECK(r.v_phys(4, 2) == Approx(0.1 * 14 / 3.0));

  std::string bytes;
  {
    std::ifstream in(f, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  std::string bad = bytes;
  bad[100] ^= 1;
  std::ofstream(f, std::ios::binary) << bad;
  CHECK_THROWS_AS(read_snapshot(f), InputError);
  std::ofstream(f, std::ios::binary) << bytes.substr(0, 150);
  CHECK_THROWS_AS(read_snapshot(f), InputError);
  bad = bytes;
  bad[0] = 'X';
  std::ofstream(f, std::ios::binary) << bad;
  CHECK_THROWS_AS(read_snapshot(f), InputError);
  CHECK_THROWS_AS(read_snapshot(f + ".missing"), InputError);
  CHECK_THROWS_AS(write_snapshot("/nonexistent-dir/x.bin", s), InputError);
}
