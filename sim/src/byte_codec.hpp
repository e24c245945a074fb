#pragma once
// Raw little-endian byte appends and bounds-checked reads for the checkpoint format (private to sim/).
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "roughcool/theory/error.hpp"

namespace roughcool::sim::detail {

template <class T>
void put(std::string& s, const T& x) {
  s.append(reinterpret_cast<const char*>(&x), sizeof(T));
}
template <class T, class A>
void put_vec(std::string& s, const std::vector<T, A>& v) {
  put<std::uint64_t>(s, v.size());
  if (!v.empty()) s.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}
template <class T>
T get(const std::string& s, std::size_t& pos) {
  if (sizeof(T) > s.size() - pos) throw InputError("checkpoint is truncated");
  T x;
  std::memcpy(&x, s.data() + pos, sizeof(T));
  pos += sizeof(T);
  return x;
}
template <class T, class A>
void get_vec(const std::string& s, std::size_t& pos, std::vector<T, A>& v, std::size_t expect) {
  const auto n = get<std::uint64_t>(s, pos);
  if (n != expect || n > (s.size() - pos) / sizeof(T)) throw InputError("checkpoint is truncated or inconsistent");
  v.resize(n);
  // An empty vector's data() may be null, and memcpy from or to null is undefined even for 0 bytes.
  if (n > 0) std::memcpy(v.data(), s.data() + pos, n * sizeof(T));
  pos += n * sizeof(T);
}

}  // namespace roughcool::sim::detail
