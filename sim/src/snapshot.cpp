#include "roughcool/sim/snapshot.hpp"

#include <fmt/format.h>

#include <boost/crc.hpp>
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "roughcool/sim/snapshot_hdf5.hpp"
#include "roughcool/theory/error.hpp"
#include "roughcool/theory/output_file.hpp"

namespace roughcool::sim {

namespace detail {

std::uint32_t crc32(const void* data, std::size_t n) {
  boost::crc_32_type c;
  c.process_bytes(data, n);
  return c.checksum();
}

std::string read_file(const std::string& path, const std::string& what) {
  // Checked before opening: a FIFO would block the open, and a device such as /dev/zero has no end.
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(fmt::format("cannot read {} '{}': it is a directory", what, path));
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw InputError(fmt::format("cannot read {} '{}': it is not a regular file (a device, FIFO or socket)", what, path));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("cannot read {} '{}': {}", what, path, std::strerror(errno)));
  std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(fmt::format("cannot read {} '{}'", what, path));
  return s;
}

}  // namespace detail

namespace {
constexpr char magic[8] = {'R', 'C', 'S', 'N', 'A', 'P', '0', '1'};
constexpr std::uint32_t format_version = 2, fixed_size = 96;
constexpr std::size_t padded(std::size_t m) { return (m + 7) / 8 * 8; }

template <class T>
void put_at(std::string& s, std::size_t off, T x) {
  std::memcpy(s.data() + off, &x, sizeof(T));
}
template <class T>
T get_at(const std::string& s, std::size_t off) {
  T x;
  std::memcpy(&x, s.data() + off, sizeof(T));
  return x;
}
}  // namespace

Provenance snapshot_provenance(std::string_view command, const std::string& model, const std::string& method,
                               const Material& m, const Cohesion& c) {
  Provenance p = Provenance::for_command(command);
  p.set("model", model).set("method", method).material(m).set("cohesion_kappa", c.kappa);
  p.set("cohesion_units", "sqrt(T_tr(0))^(6/5)");
  return p;
}

void write_snapshot(const std::string& path, const Snapshot& s) {
  if (s.v.size() != 3 * s.N || s.w.size() != 3 * s.N) throw std::invalid_argument("write_snapshot: array sizes != 3N");
  const std::size_t M = s.provenance.size(), H = fixed_size + padded(M);
  std::string b(H + 48 * s.N, '\0');
  std::memcpy(b.data(), magic, 8);
  put_at(b, 8, format_version);
  put_at(b, 12, static_cast<std::uint32_t>(H));
  put_at(b, 16, s.N);
  put_at(b, 24, s.tau);
  put_at(b, 32, s.scale);
  put_at(b, 40, s.T_tr);
  put_at(b, 48, s.T_rot);
  put_at(b, 56, s.q);
  put_at(b, 64, s.seed);
  put_at(b, 72, s.stream);
  put_at(b, 80, s.collisions);
  put_at(b, 92, static_cast<std::uint32_t>(M));
  std::memcpy(b.data() + fixed_size, s.provenance.data(), M);
  std::memcpy(b.data() + H, s.v.data(), 24 * s.N);
  std::memcpy(b.data() + H + 24 * s.N, s.w.data(), 24 * s.N);
  put_at(b, 88, detail::crc32(b.data(), b.size()));
  write_file_atomically(path, b);
}

namespace detail {

// An intact frame (sizes, checksum) can still hold values no run writes: a mean over a NaN is NaN, a position
// outside the box falls in no cell, a particle number given twice breaks the census of top spinners. One line
// naming the field (as the HDF5 layout names it) and the row.
void check_snapshot_contents(const Snapshot& s, const std::string& path) {
  const auto bad = [&](const std::string& what) { return InputError(fmt::format("snapshot '{}': {}", path, what)); };
  const std::pair<const char*, double> scalars[] = {
      {"tau", s.tau}, {"scale", s.scale}, {"T_tr", s.T_tr}, {"T_rot", s.T_rot}, {"q", s.q}};
  for (const auto& [name, x] : scalars)
    if (!std::isfinite(x)) throw bad(fmt::format("{} = {} is not a finite number", name, x));
  if (!(s.scale > 0)) throw bad(fmt::format("scale = {} is not positive", s.scale));
  const auto finite = [&](const std::vector<double>& a, const char* name) {
    for (std::size_t k = 0; k < a.size(); ++k)
      if (!std::isfinite(a[k]))
        throw bad(fmt::format("{} of row {} (component {}) is {}, not a finite number", name, k / 3, k % 3, a[k]));
  };
  finite(s.v, "velocity");
  finite(s.w, "angular_velocity");
  finite(s.r, "position");
  if (!s.r.empty() && !(std::isfinite(s.phi) && s.phi > 0))
    throw bad(fmt::format("phi = {} is not a positive finite number", s.phi));
  for (std::size_t k = 0; k < s.r.size(); ++k)
    if (!(s.r[k] >= 0.0 && s.r[k] < s.box_length))
      throw bad(fmt::format("position of row {} (component {}) is {}, outside the box [0, {})", k / 3, k % 3, s.r[k],
                            s.box_length));
  if (!s.id.empty()) {
    std::vector<std::uint64_t> ids = s.id;
    std::sort(ids.begin(), ids.end());
    const auto twice = std::adjacent_find(ids.begin(), ids.end());
    if (twice != ids.end()) throw bad(fmt::format("id {} is given to more than one row", *twice));
  }
}

}  // namespace detail

Snapshot read_snapshot(const std::string& path) {
  std::string b = detail::read_file(path, "snapshot");
  if (detail::is_hdf5_snapshot(b)) return detail::read_snapshot_hdf5_image(path, b);  // what runs write now
  const auto bad = [&](const char* why) { return InputError(fmt::format("snapshot '{}' is {}", path, why)); };
  if (b.size() < fixed_size || std::memcmp(b.data(), magic, 8) != 0) throw bad("not a roughcool snapshot");
  const auto v = get_at<std::uint32_t>(b, 8);
  if (v != 1 && v != 2) throw bad("of an unknown format version");
  const std::size_t H = get_at<std::uint32_t>(b, 12), M = get_at<std::uint32_t>(b, 92);
  if (v == 1 ? (H != fixed_size || M != 0) : (M > b.size() || H != fixed_size + padded(M)))
    throw bad("corrupt (header size)");
  Snapshot s;
  s.N = get_at<std::uint64_t>(b, 16);
  if (s.N == 0 || H > b.size() || s.N > (b.size() - H) / 48 || b.size() != H + 48 * s.N)
    throw bad("truncated or corrupt");
  const std::uint32_t stored = get_at<std::uint32_t>(b, 88);
  put_at<std::uint32_t>(b, 88, 0);
  if (detail::crc32(b.data(), b.size()) != stored) throw bad("corrupt (checksum mismatch)");
  s.tau = get_at<double>(b, 24);
  s.scale = get_at<double>(b, 32);
  s.T_tr = get_at<double>(b, 40);
  s.T_rot = get_at<double>(b, 48);
  s.q = get_at<double>(b, 56);
  s.seed = get_at<std::uint64_t>(b, 64);
  s.stream = get_at<std::uint64_t>(b, 72);
  s.collisions = get_at<std::uint64_t>(b, 80);
  s.provenance.assign(b.data() + fixed_size, M);
  s.v.resize(3 * s.N);
  s.w.resize(3 * s.N);
  std::memcpy(s.v.data(), b.data() + H, 24 * s.N);
  std::memcpy(s.w.data(), b.data() + H + 24 * s.N, 24 * s.N);
  detail::check_snapshot_contents(s, path);
  return s;
}

}  // namespace roughcool::sim
