// Fuzz target: resuming an event-driven run from a checkpoint whose contents are arbitrary but whose framing is
// intact (the target rewrites the size field and the checksum, which would otherwise stop almost every input at
// the checksum). This reaches the run's header (identity, rows) and the engine state, and then runs the resumed
// simulation to the end of its short run.
//
// Input: one byte choosing the run (bit 0: without or with the t_c model, whose checkpoint has one more array),
// then a checkpoint file. A bad checkpoint must give InputError or InvalidParameter (the CLI's one line and exit
// 2); a state that collapses, CollapseDetected. Anything else (another exception, a crash, a sanitizer report,
// a hang) is a bug.
#include <filesystem>
#include <string>

#include "checkpoint_runs.hpp"
#include "fuzz_support.hpp"
#include "roughcool/sim/run.hpp"
#include "roughcool/sim/snapshot.hpp"
#include "roughcool/theory/error.hpp"


extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1 + 28) return 0;
  const bool tc_model = (data[0] & 1) != 0;
  std::string file(reinterpret_cast<const char*>(data + 1), size - 1);
  const std::uint64_t n = file.size() - 28;
  file.replace(16, 8, reinterpret_cast<const char*>(&n), 8);
  const std::uint32_t crc = roughcool::sim::detail::crc32(file.data() + 24, n);
  file.replace(file.size() - 4, 4, reinterpret_cast<const char*>(&crc), 4);

  const std::string dir = roughcool::fuzz::scratch_path("checkpoint_dir");
  std::filesystem::create_directories(dir);
  roughcool::fuzz::write_bytes(dir + "/checkpoint.bin", file.data(), file.size());
  roughcool::sim::RunOptions o = roughcool::fuzz::checkpoint_options(dir);
  o.resume = true;
  o.checkpoints = false;
  try {
    roughcool::sim::run(roughcool::fuzz::checkpoint_params(tc_model), o);
  } catch (const roughcool::InputError&) {
  } catch (const roughcool::InvalidParameter&) {
  } catch (const roughcool::sim::CollapseDetected&) {
  }
  return 0;
}
