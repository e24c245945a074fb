#include "roughcool/theory/output_file.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "roughcool/theory/error.hpp"

namespace roughcool {

namespace {

[[noreturn]] void fail(const std::string& path, int error) {
  throw InputError(fmt::format("cannot write output file '{}': {}", path,
                               error != 0 ? std::strerror(error) : "the write did not complete"));
}

/// Writes the parts into `file` (created or truncated); on failure removes it if `remove_on_failure` and throws
/// naming `shown`.
void write_parts(const std::string& file, const std::string& shown, std::initializer_list<std::string_view> parts,
                 bool remove_on_failure) {
  errno = 0;
  std::FILE* f = std::fopen(file.c_str(), "wb");
  if (f == nullptr) fail(shown, errno);
  int error = 0;
  for (const std::string_view part : parts)
    if (std::fwrite(part.data(), 1, part.size(), f) != part.size()) {
      error = errno != 0 ? errno : EIO;
      break;
    }
  if (std::fclose(f) != 0 && error == 0) error = errno != 0 ? errno : EIO;
  if (error != 0) {
    if (remove_on_failure) std::remove(file.c_str());
    fail(shown, error);
  }
}

}  // namespace

void write_file_atomically(const std::string& path, std::string_view text) { write_file_atomically(path, {text}); }

void write_file_atomically(const std::string& path, std::initializer_list<std::string_view> parts) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(path, ec);
  if (fs::is_symlink(st)) {  // replace the link's target, keep the link
    const fs::path target = fs::weakly_canonical(fs::path(path), ec);
    if (ec) fail(path, ec.value());
    write_file_atomically(target.string(), parts);
    return;
  }
  if (fs::exists(st) && !fs::is_regular_file(st)) {  // -o /dev/stdout, a named pipe: write into it
    write_parts(path, path, parts, false);
    return;
  }
  const std::string tmp = path + ".tmp";
  write_parts(tmp, path, parts, true);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    std::remove(tmp.c_str());
    fail(path, error);
  }
}

void create_output_directory(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!ec && !fs::is_directory(dir, ec)) ec = std::make_error_code(std::errc::not_a_directory);
  if (ec) throw InputError(fmt::format("cannot create output directory '{}': {}", dir, ec.message()));
  const std::string probe = (fs::path(dir) / ".roughcool-write-test.tmp").string();
  errno = 0;
  std::FILE* f = std::fopen(probe.c_str(), "wb");
  if (f == nullptr)
    throw InputError(fmt::format("output directory '{}' is not writable: {}", dir,
                                 errno != 0 ? std::strerror(errno) : "the probe file could not be made"));
  std::fclose(f);
  std::remove(probe.c_str());
}

}  // namespace roughcool
