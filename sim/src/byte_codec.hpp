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
  s.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}
template <class T>
T get(const std::string& s, std::size_t& pos) {
  if (pos + sizeof(T) > s.size()) throw InputError("checkpoint is truncated");
  T x;
  std::memcpy(&x, s.data() + pos, sizeof(T));
  pos += sizeof(T);
  return x;
}
template <class T, class A>
void get_vec(const std::string& s, std::size_t& pos, std::vector<T, A>& v, std::size_t expect) {
  const auto n = get<std::uint64_t>(s, pos);
  if (n != expect || pos + n * sizeof(T) > s.size()) throw InputError("checkpoint is truncated or inconsistent");
  v.resize(n);
  std::memcpy(v.data(), s.data() + pos, n * sizeof(T));
  pos += n * sizeof(T);
}

}  // namespace roughcool::sim::detail
