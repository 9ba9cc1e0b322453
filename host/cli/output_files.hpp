// Writing result files so that an interrupted run leaves the old file or the new one, never a partial one.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string_view>

namespace fcomb::cli {

// Thrown when an output cannot be written (bad folder, permissions, full disk): the CLI exits with code 2.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Creates the parent folder if missing, writes `text` to a temporary file beside `path`, flushes and renames it
// into place.
void write_file_atomically(const std::filesystem::path& path, std::string_view text);

}  // namespace fcomb::cli
