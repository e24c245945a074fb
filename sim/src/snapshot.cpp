#include "roughcool/sim/snapshot.hpp"

#include <fmt/format.h>

#include <boost/crc.hpp>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>

#include "roughcool/theory/error.hpp"

namespace roughcool::sim {

namespace detail {

std::uint32_t crc32(const void* data, std::size_t n) {
  boost::crc_32_type c;
  c.process_bytes(data, n);
  return c.checksum();
}

void write_file_atomically(const std::string& path, const std::string& bytes) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(fmt::format("cannot write output file '{}'", path));
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw InputError(fmt::format("cannot write output file '{}'", path));
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw InputError(fmt::format("cannot write output file '{}'", path));
  }
}

std::string read_file(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("cannot read {} '{}'", what, path));
  std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(fmt::format("cannot read {} '{}'", what, path));
  return s;
}

}  // namespace detail

namespace {
constexpr char magic[8] = {'R', 'C', 'S', 'N', 'A', 'P', '0', '1'};
constexpr std::uint32_t version = 1, header_size = 96;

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

void write_snapshot(const std::string& path, const Snapshot& s) {
  if (s.v.size() != 3 * s.N || s.w.size() != 3 * s.N) throw std::invalid_argument("write_snapshot: array sizes != 3N");
  std::string b(header_size + 48 * s.N, '\0');
  std::memcpy(b.data(), magic, 8);
  put_at(b, 8, version);
  put_at(b, 12, header_size);
  put_at(b, 16, s.N);
  put_at(b, 24, s.tau);
  put_at(b, 32, s.scale);
  put_at(b, 40, s.T_tr);
  put_at(b, 48, s.T_rot);
  put_at(b, 56, s.q);
  put_at(b, 64, s.seed);
  put_at(b, 72, s.stream);
  put_at(b, 80, s.collisions);
  std::memcpy(b.data() + header_size, s.v.data(), 24 * s.N);
  std::memcpy(b.data() + header_size + 24 * s.N, s.w.data(), 24 * s.N);
  put_at(b, 88, detail::crc32(b.data(), b.size()));
  detail::write_file_atomically(path, b);
}

Snapshot read_snapshot(const std::string& path) {
  std::string b = detail::read_file(path, "snapshot");
  const auto bad = [&](const char* why) { return InputError(fmt::format("snapshot '{}' is {}", path, why)); };
  if (b.size() < header_size || std::memcmp(b.data(), magic, 8) != 0) throw bad("not a roughcool snapshot");
  if (get_at<std::uint32_t>(b, 8) != version) throw bad("of an unknown format version");
  if (get_at<std::uint32_t>(b, 12) != header_size) throw bad("corrupt (header size)");
  Snapshot s;
  s.N = get_at<std::uint64_t>(b, 16);
  if (s.N > (b.size() - header_size) / 48 || b.size() != header_size + 48 * s.N) throw bad("truncated or corrupt");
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
  s.v.resize(3 * s.N);
  s.w.resize(3 * s.N);
  std::memcpy(s.v.data(), b.data() + header_size, 24 * s.N);
  std::memcpy(s.w.data(), b.data() + header_size + 24 * s.N, 24 * s.N);
  return s;
}

}  // namespace roughcool::sim
