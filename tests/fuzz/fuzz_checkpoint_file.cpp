// Fuzz target: the framing of checkpoint files (magic, version, size, checksum) on arbitrary file contents.
// Anything but the payload the size field announces, or InputError, is a bug.
#include <cstdlib>

#include "fuzz_support.hpp"
#include "roughcool/sim/protocol.hpp"
#include "roughcool/theory/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = roughcool::fuzz::scratch_path("checkpoint_file");
  roughcool::fuzz::write_bytes(path, data, size);
  try {
    const std::string payload = roughcool::sim::detail::read_checkpoint(path, "RCSIMCKP", 3);
    if (payload.size() + 28 != size) std::abort();
  } catch (const roughcool::InputError&) {
  }
  return 0;
}
