// Fuzz target: the binary snapshot reader on arbitrary file contents. Anything but a snapshot that holds what
// its header says, or InputError, is a bug.
#include <cstdlib>

#include "fuzz_support.hpp"
#include "roughcool/sim/snapshot.hpp"
#include "roughcool/theory/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = roughcool::fuzz::scratch_path("snapshot");
  roughcool::fuzz::write_bytes(path, data, size);
  try {
    const roughcool::sim::Snapshot s = roughcool::sim::read_snapshot(path);
    if (s.N == 0 || s.v.size() != 3 * s.N || s.w.size() != 3 * s.N) std::abort();
  } catch (const roughcool::InputError&) {
  }
  return 0;
}
