// Snapshot format: round trip, provenance, reading format 1, and detection of corruption.
#include "roughcool/sim/snapshot.hpp"
#include "fixtures.hpp"

#include <catch2/catch.hpp>
#include <cstring>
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
  const std::string f = test::scratch_file("snapshot.bin").string();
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

TEST_CASE("snapshot: format 2 carries the provenance and format 1 files are still read") {
  Snapshot s;
  s.N = 2;
  s.tau = 1.5;
  s.v = {1, 2, 3, 4, 5, 6};
  s.w = {-1, -2, -3, -4, -5, -6};
  s.provenance = Provenance().set("program", "test").set("eps", "0.9").lines();  // 23 bytes: padded to 24
  const std::string f = test::scratch_file("snapshot2.bin").string();
  write_snapshot(f, s);
  CHECK(std::filesystem::file_size(f) == 96 + 24 + 48 * 2);  // the documented layout
  const Snapshot r = read_snapshot(f);
  CHECK(r.provenance == "program: test\neps: 0.9\n");
  CHECK(r.v == s.v);
  CHECK(r.w == s.w);

  // A version-1 file, written byte by byte from the version-1 layout (no provenance, header of 96 bytes).
  std::string b(96 + 48 * 2, '\0');
  const auto put = [&](std::size_t off, const auto x) { std::memcpy(b.data() + off, &x, sizeof x); };
  std::memcpy(b.data(), "RCSNAP01", 8);
  put(8, std::uint32_t{1});
  put(12, std::uint32_t{96});
  put(16, std::uint64_t{2});
  put(24, 1.5);
  put(32, 1.0);
  std::memcpy(b.data() + 96, s.v.data(), 48);
  std::memcpy(b.data() + 144, s.w.data(), 48);
  put(88, detail::crc32(b.data(), b.size()));
  std::ofstream(f, std::ios::binary | std::ios::trunc) << b;
  const Snapshot old = read_snapshot(f);
  CHECK(old.provenance.empty());
  CHECK(old.tau == 1.5);
  CHECK(old.w == s.w);
  // Version 1 with a provenance length is refused.
  const auto refused = [&](std::string bytes) {
    std::memset(bytes.data() + 88, 0, 4);
    const std::uint32_t crc = detail::crc32(bytes.data(), bytes.size());  // a valid checksum: the header must fail
    std::memcpy(bytes.data() + 88, &crc, 4);
    std::ofstream(f, std::ios::binary | std::ios::trunc) << bytes;
    CHECK_THROWS_AS(read_snapshot(f), InputError);
  };
  put(92, std::uint32_t{8});
  refused(b);
  // Version 2: a header size that is not 96 + M rounded up, M beyond the file, and N = 0.
  write_snapshot(f, s);
  std::string v2;
  {
    std::ifstream in(f, std::ios::binary);
    v2.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const auto with = [&](std::size_t off, std::uint32_t x) {
    std::string c = v2;
    std::memcpy(c.data() + off, &x, 4);
    return c;
  };
  refused(with(12, 96 + 16));      // M = 23 needs H = 120
  refused(with(92, 1u << 30));     // M larger than the file
  refused(with(92, 31));           // M = 31 needs H = 128, the file says 120
  std::string empty = v2.substr(0, 120);
  std::memset(empty.data() + 16, 0, 8);  // N = 0 and no arrays
  refused(empty);
}
