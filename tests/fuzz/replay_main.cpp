// Feeds every file given (or found in a directory given) to LLVMFuzzerTestOneInput once: the committed corpus
// and the regression inputs replayed as an ordinary test, without libFuzzer. A crash or sanitizer report fails.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz_support.hpp"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  std::vector<fs::path> inputs;
  for (int k = 1; k < argc; ++k) {
    if (fs::is_directory(argv[k])) {
      for (const auto& e : fs::directory_iterator(argv[k]))
        if (e.is_regular_file()) inputs.push_back(e.path());
    } else if (fs::is_regular_file(argv[k])) {
      inputs.emplace_back(argv[k]);
    } else {
      std::fprintf(stderr, "replay: no such file or directory: %s\n", argv[k]);
      return 2;
    }
  }
  std::sort(inputs.begin(), inputs.end());
  if (inputs.empty()) {
    std::fprintf(stderr, "replay: no inputs\n");
    return 2;
  }
  for (const auto& p : inputs) {
    std::ifstream in(p, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  // The targets' scratch files (fuzz_support.hpp) are this process's: removed.
  std::string mine(1, '_');
  mine += std::to_string(getpid());
  for (const auto& e : fs::directory_iterator(fs::temp_directory_path())) {
    const std::string name = e.path().filename().string();
    if (name.rfind("roughcool_fuzz_", 0) == 0 && name.size() > mine.size() &&
        name.compare(name.size() - mine.size(), mine.size(), mine) == 0)
      fs::remove_all(e.path());
  }
  std::printf("replayed %zu inputs\n", inputs.size());
  return 0;
}
