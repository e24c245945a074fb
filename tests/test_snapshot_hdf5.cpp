// HDF5 snapshots: round trip with positions and ids, DSMC-like snapshots without positions, the provenance as
// attributes; truncated (at any length), corrupt (a flipped byte anywhere), foreign and changed-in-place files refused
// with one line naming the file.
#include "roughcool/sim/snapshot_hdf5.hpp"

#include <hdf5.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <vector>

#include "fixtures.hpp"
#include "roughcool/sim/protocol.hpp"
#include "roughcool/sim/run.hpp"
#include "roughcool/theory/error.hpp"

using namespace roughcool;
using namespace roughcool::sim;

namespace {

Snapshot sample(bool positions) {
  Snapshot s;
  s.N = 4;
  s.tau = 12.5;
  s.scale = 4.0;  // engine units: the file holds value / 4 exactly (a power of two)
  s.T_tr = 0.25;
  s.T_rot = 0.125;
  s.q = 0.4;
  s.seed = 77;
  s.stream = 2;
  s.collisions = 1234;
  s.provenance = "program: roughcool\ncommand: sim\neps: 0.9\nN: 4\nmethod: event-driven MD\n";
  for (int i = 0; i < 12; ++i) {
    s.v.push_back(0.5 * i - 2.0);
    s.w.push_back(-0.25 * i);
    if (positions) s.r.push_back(0.75 * i);
  }
  if (positions) {
    s.box_length = 9.0;
    s.phi = 0.1;
    s.id = {3, 1, 0, 2};
  }
  return s;
}

std::string bytes_of(const std::string& f) {
  std::ifstream in(f, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
void put_bytes(const std::string& f, const std::string& b) { std::ofstream(f, std::ios::binary) << b; }

// The message of a refused snapshot: one line that names the file.
void check_one_line(const InputError& e, const std::string& f) {
  const std::string m = e.what();
  CHECK(m.find('\n') == std::string::npos);
  CHECK(m.find("snapshot '" + f + "'") != std::string::npos);
}

}  // namespace

TEST_CASE("hdf5 snapshot: round trip with positions, ids and provenance, in physical units") {
  const Snapshot s = sample(true);
  const std::string f = test::scratch_file("snap.h5").string();
  write_snapshot_hdf5(f, s);
  CHECK(!std::filesystem::exists(f + ".tmp"));
  const Snapshot r = read_snapshot(f);  // the reader of every format
  CHECK(r.N == 4);
  CHECK(r.tau == 12.5);
  CHECK(r.scale == 1.0);
  CHECK(r.T_tr == 0.25);
  CHECK(r.T_rot == 0.125);
  CHECK(r.seed == 77);
  CHECK(r.stream == 2);
  CHECK(r.collisions == 1234);
  CHECK(r.provenance == s.provenance);
  CHECK(r.box_length == 9.0);
  CHECK(r.phi == 0.1);
  CHECK(r.id == s.id);
  REQUIRE(r.v.size() == 12);
  for (int k = 0; k < 12; ++k) {
    CHECK(r.v[k] == s.v[k] / 4.0);
    CHECK(r.w[k] == s.w[k] / 4.0);
    CHECK(r.r[k] == s.r[k]);
  }
  // The same through the HDF5 C API, as any other reader sees it: numbers of the provenance as numbers.
  const hid_t file = H5Fopen(f.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(file >= 0);
  const hid_t g = H5Gopen2(file, "provenance", H5P_DEFAULT);
  REQUIRE(g >= 0);
  const hid_t a = H5Aopen(g, "eps", H5P_DEFAULT);
  double eps = 0;
  REQUIRE(H5Aread(a, H5T_NATIVE_DOUBLE, &eps) >= 0);
  CHECK(eps == 0.9);
  const hid_t t = H5Aget_type(H5Aopen(g, "method", H5P_DEFAULT));
  CHECK(H5Tget_class(t) == H5T_STRING);
  const hid_t d = H5Dopen2(file, "position", H5P_DEFAULT);
  CHECK(d >= 0);
  H5Dclose(d);
  H5Aclose(a);
  H5Gclose(g);
  H5Fclose(file);
}

TEST_CASE("hdf5 snapshot: without positions (DSMC) there is no position dataset, and ids default to 0..N-1") {
  const std::string f = test::scratch_file("snap_dsmc.h5").string();
  write_snapshot_hdf5(f, sample(false));
  const Snapshot r = read_snapshot_hdf5(f);
  CHECK(r.r.empty());
  CHECK(r.box_length == 0.0);
  CHECK(r.id == std::vector<std::uint64_t>{0, 1, 2, 3});
}

TEST_CASE("hdf5 snapshot: truncated, corrupt and foreign files are refused with one message") {
  const std::string f = test::scratch_file("snap_bad.h5").string();
  write_snapshot_hdf5(f, sample(true));
  const std::string good = bytes_of(f);
  put_bytes(f, good.substr(0, good.size() / 2));
  CHECK_THROWS_AS(read_snapshot(f), InputError);
  put_bytes(f, good.substr(0, 8));
  CHECK_THROWS_AS(read_snapshot(f), InputError);
  // One flipped bit in the last velocity value (the arrays are written last; their checksum is ours).
  // The stored bytes of v[11] / 4 = 0.875 (a value that occurs once) with one bit changed.
  std::string flipped = good;
  const double last = 0.875;
  const std::string pattern(reinterpret_cast<const char*>(&last), 8);
  const std::size_t pos = flipped.find(pattern);
  REQUIRE(pos != std::string::npos);
  flipped[pos] ^= 1;
  put_bytes(f, flipped);
  REQUIRE_THROWS_AS(read_snapshot(f), InputError);
  try {
    read_snapshot(f);
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("checksum") != std::string::npos);
  }
  // An HDF5 file that is not a snapshot.
  const hid_t file = H5Fcreate(f.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  REQUIRE(file >= 0);
  H5Fclose(file);
  try {
    read_snapshot(f);
    FAIL("a foreign HDF5 file was read");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("not a roughcool snapshot") != std::string::npos);
  }
}

TEST_CASE("hdf5 snapshot: the event-driven run writes positions inside the box, at contact distance at least") {
  Params p;
  p.N = 200;
  p.phi = 0.1;
  p.seed = 3;
  RunOptions o;
  o.tau_max = 1.0;
  o.snapshot_tau = {1.0};
  o.dir = test::fresh_dir("hdf5_run").string();
  const SimRunResult res = run(p, o);
  REQUIRE(res.snapshots.size() == 1);
  CHECK(res.snapshots[0].ends_with(".h5"));
  const Snapshot s = read_snapshot(res.snapshots[0]);
  // L from phi = N (pi/6) / L^3, an independent route to the box length.
  const double L = std::cbrt(200 * 3.141592653589793 / 6 / 0.1);
  CHECK(s.box_length == Approx(L).epsilon(1e-12));
  CHECK(s.phi == 0.1);
  REQUIRE(s.r.size() == 600);
  double closest = 1e300;
  for (std::size_t i = 0; i < 200; ++i) {
    for (int d = 0; d < 3; ++d) {
      CHECK(s.r[3 * i + d] >= 0.0);
      CHECK(s.r[3 * i + d] < L);
    }
    for (std::size_t j = 0; j < i; ++j) {
      double r2 = 0;
      for (int d = 0; d < 3; ++d) {
        double x = s.r[3 * i + d] - s.r[3 * j + d];
        x -= L * std::round(x / L);
        r2 += x * x;
      }
      closest = std::min(closest, r2);
    }
  }
  CHECK(std::sqrt(closest) >= 1.0 - 1e-9);  // hard spheres of diameter 1 never overlap
}

// A flipped bit in the HDF5 metadata of a snapshot crashed the HDF5 library (segmentation fault) or hung it: the
// checksum of the user block is now verified before the library reads anything.
TEST_CASE("hdf5 snapshot: a flipped byte anywhere in the file is refused with one line, before HDF5 reads it") {
  const std::string f = test::scratch_file("snap_flip.h5").string();
  write_snapshot_hdf5(f, sample(true));
  const std::string good = bytes_of(f);
  REQUIRE(good.size() > 512);
  std::size_t refused = 0, named = 0;
  for (const char mask : {'\x01', '\xff'}) {
    for (std::size_t i = 0; i < good.size(); ++i) {
      std::string b = good;
      b[i] ^= mask;
      try {
        detail::read_snapshot_hdf5_image(f, b);  // what read_snapshot(f) does with the file's bytes
      } catch (const InputError& e) {
        ++refused;
        const std::string m = e.what();
        if (m.find('\n') == std::string::npos && m.find("snapshot '" + f + "'") != std::string::npos) ++named;
      }
    }
  }
  CHECK(refused == 2 * good.size());
  CHECK(named == refused);
  // The same through the file, at a byte of the HDF5 superblock, of the user block and of the last array.
  for (const std::size_t i : {std::size_t{3}, std::size_t{100}, std::size_t{512 + 9}, good.size() - 1}) {
    std::string b = good;
    b[i] ^= '\x04';
    put_bytes(f, b);
    try {
      read_snapshot(f);
      FAIL("a snapshot with byte " << i << " flipped was read");
    } catch (const InputError& e) {
      check_one_line(e, f);
    }
  }
}

TEST_CASE("hdf5 snapshot: a file cut at any length, or lengthened, is refused with one line") {
  const std::string f = test::scratch_file("snap_cut.h5").string();
  write_snapshot_hdf5(f, sample(false));
  const std::string good = bytes_of(f);
  std::size_t refused = 0;
  for (std::size_t n = 0; n < good.size(); ++n) {
    try {
      detail::read_snapshot_hdf5_image(f, good.substr(0, n));
    } catch (const InputError& e) {
      ++refused;
      if (n % 997 == 0) check_one_line(e, f);
    }
  }
  CHECK(refused == good.size());
  for (const std::size_t n : {std::size_t{0}, std::size_t{20}, std::size_t{600}, good.size() - 1}) {
    put_bytes(f, good.substr(0, n));
    try {
      read_snapshot(f);
      FAIL("a snapshot cut to " << n << " bytes was read");
    } catch (const InputError& e) {
      check_one_line(e, f);
    }
  }
  put_bytes(f, good + std::string(8, '\0'));
  try {
    read_snapshot(f);
    FAIL("a lengthened snapshot was read");
  } catch (const InputError& e) {
    check_one_line(e, f);
    CHECK(std::string(e.what()).find("header says") != std::string::npos);
  }
}

TEST_CASE("hdf5 snapshot: foreign files are refused with one line") {
  const std::string f = test::scratch_file("snap_foreign.h5").string();
  // An HDF5 file with a user block that is not ours, a text file, and our magic before anything else.
  {
    const hid_t fcpl = H5Pcreate(H5P_FILE_CREATE);
    REQUIRE(H5Pset_userblock(fcpl, 512) >= 0);
    const hid_t file = H5Fcreate(f.c_str(), H5F_ACC_TRUNC, fcpl, H5P_DEFAULT);
    REQUIRE(file >= 0);
    H5Fclose(file);
    H5Pclose(fcpl);
  }
  const std::string text = "tau,T_tr,T_rot\n0,1,0\n";
  const std::string magic_only = "RCSNAPH5" + std::string(600, 'x');
  for (const std::string& b : {bytes_of(f), text, magic_only}) {
    put_bytes(f, b);
    try {
      read_snapshot(f);
      FAIL("a foreign file was read");
    } catch (const InputError& e) {
      check_one_line(e, f);
    }
  }
}

// h5py's mode "r+" goes through the same HDF5 library: the file is changed by that library in place (an attribute
// rewritten with the same size, a value of an array) and no longer matches its checksum. The test with h5py itself
// is in cli_analyze.
TEST_CASE("hdf5 snapshot: a snapshot changed in place by the HDF5 library (as h5py r+ does) is refused") {
  const std::string f = test::scratch_file("snap_rplus.h5").string();
  write_snapshot_hdf5(f, sample(true));
  const std::size_t size = bytes_of(f).size();
  {
    const hid_t file = H5Fopen(f.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    REQUIRE(file >= 0);
    const hid_t a = H5Aopen(file, "tau", H5P_DEFAULT);
    const double tau = 99.0;
    REQUIRE(H5Awrite(a, H5T_NATIVE_DOUBLE, &tau) >= 0);
    H5Aclose(a);
    H5Fclose(file);
  }
  CHECK(bytes_of(f).size() == size);  // the size alone does not tell
  try {
    read_snapshot(f);
    FAIL("a snapshot with a rewritten attribute was read");
  } catch (const InputError& e) {
    check_one_line(e, f);
    CHECK(std::string(e.what()).find("checksum") != std::string::npos);
  }
  write_snapshot_hdf5(f, sample(true));
  {
    const hid_t file = H5Fopen(f.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    REQUIRE(file >= 0);
    const hid_t d = H5Dopen2(file, "velocity", H5P_DEFAULT);
    std::vector<double> v(12, 0.0);
    REQUIRE(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) >= 0);
    H5Dclose(d);
    H5Fclose(file);
  }
  CHECK_THROWS_AS(read_snapshot(f), InputError);
}

TEST_CASE("hdf5 and binary snapshots: NaN values, positions outside the box and repeated ids behind an intact frame "
          "are refused with one line naming the field") {
  const std::string f = test::scratch_file("contents.h5").string();
  const auto refused = [&](const Snapshot& s, const std::string& field, bool binary = false) {
    if (binary)
      write_snapshot(f, s);
    else
      write_snapshot_hdf5(f, s);
    try {
      (void)read_snapshot(f);
      FAIL("a snapshot with a bad " << field << " was read");
    } catch (const InputError& e) {
      check_one_line(e, f);
      CHECK_THAT(std::string(e.what()), Catch::Matchers::Contains(field));
    }
  };
  write_snapshot_hdf5(f, sample(true));
  CHECK_NOTHROW(read_snapshot(f));
  Snapshot s = sample(true);
  s.v[4] = std::numeric_limits<double>::quiet_NaN();
  refused(s, "velocity of row 1 (component 1) is nan");
  s = sample(true);
  s.w[11] = std::numeric_limits<double>::infinity();
  refused(s, "angular_velocity of row 3 (component 2) is inf");
  s = sample(true);
  s.r[6] = 9.0;  // the box is [0, 9)
  refused(s, "position of row 2 (component 0) is 9, outside the box [0, 9)");
  s = sample(true);
  s.r[0] = -1e-3;
  refused(s, "position of row 0 (component 0)");
  s = sample(true);
  s.id = {3, 1, 3, 2};
  refused(s, "id 3 is given to more than one row");
  s = sample(true);
  s.tau = std::numeric_limits<double>::quiet_NaN();
  refused(s, "tau = nan is not a finite number");
  // The binary format of earlier versions (checksummed too): a NaN spin is refused the same way.
  s = sample(false);
  s.w[0] = std::numeric_limits<double>::quiet_NaN();
  refused(s, "angular_velocity of row 0 (component 0) is nan", true);
}
