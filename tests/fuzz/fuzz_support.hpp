#pragma once
// Shared by the fuzz targets: a scratch file for readers that take a path.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace roughcool::fuzz {

/// A file of this process in the temporary directory ($TMPDIR; the build tree for the tests), rewritten per input.
inline const std::string& scratch_path(const char* what) {
  static const std::string path =
      (std::filesystem::temp_directory_path() / (std::string("roughcool_fuzz_") + what + "_" + std::to_string(getpid())))
          .string();
  return path;
}

inline void write_bytes(const std::string& path, const void* data, std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
}

}  // namespace roughcool::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
