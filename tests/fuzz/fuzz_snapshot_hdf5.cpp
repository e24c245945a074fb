// Fuzz target: the HDF5 snapshot reader behind its frame. The target rewrites the frame in the 512-byte user block
// (magic, version, CRC-32 and size), which would otherwise stop almost every input at the checksum, so that the
// bytes after it reach the HDF5 library and the reader's checks of what the file holds. Anything but a snapshot
// that holds what its attributes say, or InputError, is a bug.
#include <cstdlib>
#include <cstring>
#include <string>

#include "fuzz_support.hpp"
#include "roughcool/sim/snapshot.hpp"
#include "roughcool/sim/snapshot_hdf5.hpp"
#include "roughcool/theory/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  constexpr std::size_t user_block = 512, checked_from = 24;
  if (size <= user_block) return 0;
  std::string bytes(reinterpret_cast<const char*>(data), size);
  std::memcpy(bytes.data(), "RCSNAPH5", 8);
  const std::uint32_t version = roughcool::sim::hdf5_snapshot_version;
  const std::uint32_t crc = roughcool::sim::detail::crc32(bytes.data() + checked_from, size - checked_from);
  const std::uint64_t n = size;
  std::memcpy(bytes.data() + 8, &version, 4);
  std::memcpy(bytes.data() + 12, &crc, 4);
  std::memcpy(bytes.data() + 16, &n, 8);
  try {
    const roughcool::sim::Snapshot s = roughcool::sim::detail::read_snapshot_hdf5_image("fuzz.h5", bytes);
    if (s.N == 0 || s.v.size() != 3 * s.N || s.w.size() != 3 * s.N || s.id.size() != s.N ||
        !(s.r.empty() || s.r.size() == 3 * s.N))
      std::abort();
  } catch (const roughcool::InputError&) {
  }
  return 0;
}
