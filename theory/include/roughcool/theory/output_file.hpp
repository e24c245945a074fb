#pragma once
// Output files are written so that a reader never sees half of one: a temporary file next to it, then rename(2).
#include <initializer_list>
#include <string>
#include <string_view>

namespace roughcool {

/// Writes `text` to `path` through PATH.tmp and rename(2). Through a symbolic link it replaces the link's target
/// and keeps the link; into a device, FIFO or socket it writes directly (a rename would replace the node).
/// InputError "cannot write output file 'PATH': REASON" (the operating system's reason) when anything fails; the
/// temporary file is then removed.
void write_file_atomically(const std::string& path, std::string_view text);
/// The same for text in several parts (a header and a payload), written one after the other.
void write_file_atomically(const std::string& path, std::initializer_list<std::string_view> parts);

/// Creates `dir` and its parents if needed and checks that a file can be written there (a probe file, removed).
/// InputError "cannot create output directory 'DIR': REASON" or "output directory 'DIR' is not writable: REASON".
void create_output_directory(const std::string& dir);

}  // namespace roughcool
