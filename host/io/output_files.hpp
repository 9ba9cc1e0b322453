// Writing result files so that an interrupted or failed run leaves the old files or the new ones, never a partial
// one, and never some of a run's files without the others.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <string_view>
#include <vector>

#include "io/input_failure.hpp"

namespace fcomb::io {

// Thrown when an output cannot be written (bad folder, permissions, full disk, a target that is a folder, a device
// or one of the run's inputs): the CLI exits with code 2.
class OutputError : public InputFailure {
 public:
  using InputFailure::InputFailure;
};

// The result files of one run, which appear together or not at all.
//
// stage(target) checks the target and creates an empty temporary beside it (short name, `.fcomb-<pid>-<k>.tmp`,
// so a long legal target name still fits the file system's limit) for the caller to write; staging every output
// before the work starts proves each one writable up front. A target is refused (OutputError) when it is a
// folder, a device node or socket, one of the run's inputs (protect_input), or the same file as another target of
// the run. A FIFO and the standard streams (/dev/stdout, /dev/stderr, /dev/fd/N, /proc/self/fd/N) are not renamed
// over: their temporary lives in the temporary folder and its bytes are written to them once everything else is in
// place.
//
// commit() first re-checks every target, then keeps a hard link to each existing target, renames every temporary
// into place and drops the links; if a rename fails, the targets already replaced get their old contents back
// (or are removed if they did not exist), so the set is all old or all new. Destroyed without commit(), it removes
// its temporaries and the folders it created. SIGINT and SIGTERM do the same for every live StagedOutputs (and
// remove every ScratchFolder, after ending the registered children) before the process ends by the signal, which
// a shell reports as exit 130 (SIGINT) or 143 (SIGTERM).
class StagedOutputs {
 public:
  StagedOutputs() = default;
  StagedOutputs(const StagedOutputs&) = delete;
  StagedOutputs& operator=(const StagedOutputs&) = delete;
  ~StagedOutputs();

  // A file the run reads: no target may be it (checked now against what is staged and at every later stage()).
  void protect_input(const std::filesystem::path& input);
  void protect_inputs(const std::vector<std::filesystem::path>& inputs);

  // Stages a new target and returns its temporary; a target staged twice is refused.
  std::filesystem::path stage(const std::filesystem::path& target);
  // The temporary of an already staged target (std::logic_error if it is not staged).
  const std::filesystem::path& staged(const std::filesystem::path& target) const;
  // Writes `bytes` to the target's temporary (staging it first if it is not), every write and the close checked.
  void write(const std::filesystem::path& target, std::string_view bytes);
  void commit();

 private:
  struct Output {
    std::filesystem::path target;  // as given
    std::filesystem::path real;    // where it lands: the resolved path, or the stream / FIFO itself
    std::filesystem::path temp;
    bool direct = false;  // a FIFO or standard stream: written, not renamed over
  };
  const Output* find(const std::filesystem::path& target) const;
  void roll_back() noexcept;
  std::vector<Output> files_;
  std::vector<std::filesystem::path> inputs_;           // canonical
  std::vector<std::filesystem::path> created_folders_;  // outermost first
  bool committed_ = false;
};

// Called first thing by the executables: SIGXFSZ ignored (a file size limit then fails the write with EFBIG, an
// OutputError like any other, and the temporaries go), and the SIGINT / SIGTERM clean-up above installed where
// the signal has its default disposition (an ignored or caught one is left as it is).
void install_process_guards();

// A fresh folder under the temporary folder (`<prefix>-XXXXXX`) for a run's scratch work, removed with all it
// holds when destroyed, and by SIGINT / SIGTERM.
class ScratchFolder {
 public:
  explicit ScratchFolder(std::string_view prefix);
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  ~ScratchFolder();
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// A child process the run waits for: SIGINT / SIGTERM send it SIGTERM and wait for it (at most about 5 s, then
// SIGKILL) before removing the scratch folders it may be writing into.
void register_child(pid_t pid);
void unregister_child(pid_t pid) noexcept;

// One file on its own: a StagedOutputs of one.
void write_file_atomically(const std::filesystem::path& path, std::string_view text);

// Writes all of `bytes` to `path` (created or truncated), then fsync and close, each checked; OutputError names
// the file and the reason (a full disk shows here, not as a short file). What it began is removed on failure.
void write_bytes_checked(const std::filesystem::path& path, std::string_view bytes);

}  // namespace fcomb::io
