// Writing result files so that an interrupted or failed run leaves the old files or the new ones, never a partial
// one, and never some of a run's files without the others.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string_view>
#include <utility>
#include <vector>

namespace fcomb::cli {

// Thrown when an output cannot be written (bad folder, permissions, full disk): the CLI exits with code 2.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The result files of one run, which appear together or not at all. stage() creates an empty temporary file beside
// the target (and its folder) and returns its path for the caller to write: staging every output before the work
// starts proves each one writable up front. Staging a target again returns the same path. commit() renames every
// staged file into place, in staging order. Destroyed
// without commit() — an error on the way — it removes its temporaries and the folders it created, so a run that
// fails at its last output (an unwritable --json) leaves no image behind either. Renames in the same folder are
// what remains to fail inside commit(); then the files not yet renamed are removed and OutputError is thrown.
class StagedOutputs {
 public:
  StagedOutputs() = default;
  StagedOutputs(const StagedOutputs&) = delete;
  StagedOutputs& operator=(const StagedOutputs&) = delete;
  ~StagedOutputs();

  std::filesystem::path stage(const std::filesystem::path& target);
  void write_text(const std::filesystem::path& target, std::string_view text);
  void commit();

 private:
  void roll_back() noexcept;
  std::vector<std::pair<std::filesystem::path, std::filesystem::path>> files_;  // (temporary, target)
  std::vector<std::filesystem::path> created_folders_;                          // outermost first
  bool committed_ = false;
};

// One file on its own: a StagedOutputs of one.
void write_file_atomically(const std::filesystem::path& path, std::string_view text);

}  // namespace fcomb::cli
