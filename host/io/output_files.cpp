#include "output_files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>
#include <system_error>

#include <fmt/format.h>

namespace fcomb::io {

namespace fs = std::filesystem;

namespace {

// What a signal must take away, for the handler: fixed slots of heap-owned C strings (and child pids), so the
// handler only loads them and makes async-signal-safe calls (kill, waitpid, nanosleep, unlink, rmdir, openat,
// getdents64, close).
constexpr std::size_t kSlots = 1024;
using Slots = std::array<std::atomic<char*>, kSlots>;
Slots g_temporaries{};  // files: unlinked
Slots g_folders{};      // folders a run created: removed when empty
Slots g_trees{};        // scratch folders: removed with everything in them
std::array<std::atomic<pid_t>, 64> g_children{};

// Removes `name` (relative to dirfd) and, when it is a folder, everything in it; async-signal-safe.
void remove_tree_at(int dirfd, const char* name, int depth) {
  if (::unlinkat(dirfd, name, 0) == 0 || errno == ENOENT) return;
  const int fd = ::openat(dirfd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return;
  struct Entry {  // struct linux_dirent64
    std::uint64_t ino;
    std::int64_t off;
    unsigned short reclen;
    unsigned char type;
    char name[1];
  };
  // Entries removed while listing may hide others: list again until a pass finds nothing to remove.
  for (int pass = 0; pass < 8 && depth < 64; ++pass) {
    bool removed = false;
    ::lseek(fd, 0, SEEK_SET);
    alignas(8) char buf[4096];
    for (;;) {
      const long n = ::syscall(SYS_getdents64, fd, buf, sizeof buf);
      if (n <= 0) break;
      for (long at = 0; at < n;) {
        const auto* e = reinterpret_cast<const Entry*>(buf + at);
        at += e->reclen;
        const char* en = e->name;
        if (en[0] == '.' && (en[1] == 0 || (en[1] == '.' && en[2] == 0))) continue;
        remove_tree_at(fd, en, depth + 1);
        removed = true;
      }
    }
    if (!removed) break;
  }
  ::close(fd);
  ::unlinkat(dirfd, name, AT_REMOVEDIR);
}

// Ends the children the run waits for (they clean up after themselves on SIGTERM), at most ~5 s, then kills them.
void end_children() {
  for (auto& slot : g_children) {
    const pid_t pid = slot.load();
    if (pid <= 0) continue;
    ::kill(pid, SIGTERM);
    bool gone = false;
    for (int i = 0; i < 500 && !gone; ++i) {
      gone = ::waitpid(pid, nullptr, WNOHANG) != 0;
      if (!gone) {
        const timespec ten_ms{0, 10'000'000};
        ::nanosleep(&ten_ms, nullptr);
      }
    }
    if (!gone) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, nullptr, 0);
    }
  }
}

void clean_up_and_reraise(int sig) {
  end_children();
  for (auto& slot : g_temporaries) {
    if (char* p = slot.load()) ::unlink(p);
  }
  for (auto& slot : g_trees) {
    if (char* p = slot.load()) remove_tree_at(AT_FDCWD, p, 0);
  }
  // The folders in any order: one that still holds a folder of the run goes in a later pass.
  for (int pass = 0; pass < 16; ++pass) {
    bool progress = false;
    for (auto& slot : g_folders) {
      char* p = slot.load();
      if (p && ::rmdir(p) == 0) {
        slot.store(nullptr);
        progress = true;
      }
    }
    if (!progress) break;
  }
  std::signal(sig, SIG_DFL);
  std::raise(sig);  // delivered when the handler returns: the process ends by the signal
}

void install_signal_cleanup() {
  static std::once_flag once;
  std::call_once(once, [] {
    struct sigaction sa {};
    sa.sa_handler = clean_up_and_reraise;
    sigemptyset(&sa.sa_mask);
    sigaddset(&sa.sa_mask, SIGINT);
    sigaddset(&sa.sa_mask, SIGTERM);
    for (int sig : {SIGINT, SIGTERM}) {
      struct sigaction old {};
      // A handler someone else installed stays theirs, and an ignored signal stays ignored (nohup, a shell's
      // background job); only the default disposition is replaced.
      if (sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_DFL) sigaction(sig, &sa, nullptr);
    }
  });
}

void put(Slots& slots, const fs::path& p) {
  install_signal_cleanup();
  char* copy = ::strdup(p.c_str());
  if (!copy) throw std::bad_alloc();
  for (auto& slot : slots) {
    char* expected = nullptr;
    if (slot.compare_exchange_strong(expected, copy)) return;
  }
  std::free(copy);  // all slots taken: still removed on a normal exit, only not on a signal
}

void take(Slots& slots, const fs::path& p) noexcept {
  for (auto& slot : slots) {
    char* cur = slot.load();
    if (cur && p == cur && slot.compare_exchange_strong(cur, nullptr)) {
      std::free(cur);
      return;
    }
  }
}

void register_temporary(const fs::path& p) { put(g_temporaries, p); }
void unregister_temporary(const fs::path& p) noexcept { take(g_temporaries, p); }

std::string errno_text(int e) { return std::error_code(e, std::generic_category()).message(); }

// The standard streams by name: written to, never renamed over (renaming over /dev/stdout would replace the link).
int stream_fd(const fs::path& p);
bool is_stream_path(const fs::path& p) { return stream_fd(p) >= 0; }

std::atomic<unsigned> g_counter{0};

fs::path temporary_beside(const fs::path& real) {
  return real.parent_path() / fmt::format(".fcomb-{}-{}.tmp", ::getpid(), g_counter++);
}

// The descriptor a standard-stream path names (/dev/stdout 1, /dev/fd/3 3, ...), -1 for any other path.
int stream_fd(const fs::path& p) {
  const std::string s = p.lexically_normal().string();
  if (s == "/dev/stdout") return 1;
  if (s == "/dev/stderr") return 2;
  for (const char* prefix : {"/dev/fd/", "/proc/self/fd/"}) {
    if (s.rfind(prefix, 0) == 0) {
      const std::string n = s.substr(std::strlen(prefix));
      if (!n.empty() && n.size() < 6 && n.find_first_not_of("0123456789") == std::string::npos) return std::stoi(n);
    }
  }
  return -1;
}

// Writes everything to fd; then fsync for regular files (where a full disk shows with delayed allocation; pipes
// and terminals have nothing to sync). Returns 0 or the errno of the first failure.
int write_fd(int fd, std::string_view bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t w = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    done += static_cast<std::size_t>(w);
  }
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && ::fsync(fd) != 0) return errno;
  return 0;
}

// Creates or truncates `path` and writes `bytes`, every write, the fsync and the close checked: 0 or an errno.
int write_new_file(const fs::path& path, std::string_view bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) return errno;
  int err = write_fd(fd, bytes);
  if (::close(fd) != 0 && err == 0) err = errno;
  return err;
}

// A stream (its descriptor, after what stdio buffered for it) or a FIFO (opened for writing): 0 or an errno.
int write_direct(const fs::path& path, std::string_view bytes) {
  if (const int fd = stream_fd(path); fd >= 0) {
    if (fd == 1) std::fflush(stdout);
    if (fd == 2) std::fflush(stderr);
    return write_fd(fd, bytes);
  }
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) return errno;
  int err = write_fd(fd, bytes);
  if (::close(fd) != 0 && err == 0) err = errno;
  return err;
}

std::string read_all(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw OutputError(fmt::format("cannot read back {}: {}", path.string(), errno_text(errno)));
  std::string out;
  char buf[65536];
  for (;;) {
    const ssize_t r = ::read(fd, buf, sizeof buf);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) break;
    out.append(buf, static_cast<std::size_t>(r));
  }
  ::close(fd);
  return out;
}

// What a target is before anything is written. Throws OutputError for what may not be a target.
struct Resolved {
  fs::path real;
  bool direct = false;
};
Resolved resolve_target(const fs::path& target) {
  if (target.empty()) throw OutputError("an output path is empty");
  if (is_stream_path(target)) return {target, true};
  std::error_code ec;
  const fs::file_status st = fs::status(target, ec);  // follows symlinks: the file a link names is the target
  if (st.type() == fs::file_type::directory) throw OutputError(fmt::format("output {} is a folder", target.string()));
  if (st.type() == fs::file_type::fifo) return {target, true};
  if (fs::exists(st) && st.type() != fs::file_type::regular) {
    throw OutputError(fmt::format("output {} is a device or special file, not a regular file", target.string()));
  }
  fs::path real = fs::weakly_canonical(fs::absolute(target, ec), ec);
  if (ec) throw OutputError(fmt::format("cannot resolve output {}: {}", target.string(), ec.message()));
  if (real.filename().empty()) throw OutputError(fmt::format("output {} names no file", target.string()));
  return {real, false};
}

bool same_file(const fs::path& a, const fs::path& b) {
  if (a == b) return true;
  std::error_code ec;
  return fs::equivalent(a, b, ec) && !ec;
}

}  // namespace

StagedOutputs::~StagedOutputs() {
  if (!committed_) roll_back();
}

void StagedOutputs::protect_input(const fs::path& input) {
  std::error_code ec;
  fs::path real = fs::weakly_canonical(fs::absolute(input, ec), ec);
  if (ec) real = input;
  for (const Output& o : files_) {
    if (same_file(o.real, real)) {
      throw OutputError(fmt::format("output {} is one of the run's inputs ({})", o.target.string(), input.string()));
    }
  }
  inputs_.push_back(std::move(real));
}

void StagedOutputs::protect_inputs(const std::vector<fs::path>& inputs) {
  for (const fs::path& p : inputs) protect_input(p);
}

const StagedOutputs::Output* StagedOutputs::find(const fs::path& target) const {
  for (const Output& o : files_) {
    if (o.target == target) return &o;
  }
  return nullptr;
}

const fs::path& StagedOutputs::staged(const fs::path& target) const {
  const Output* o = find(target);
  if (!o) throw std::logic_error("StagedOutputs::staged: " + target.string() + " is not staged");
  return o->temp;
}

fs::path StagedOutputs::stage(const fs::path& target) {
  if (committed_) throw std::logic_error("StagedOutputs::stage after commit");
  Resolved r = resolve_target(target);
  for (const fs::path& in : inputs_) {
    if (!r.direct && same_file(r.real, in)) {
      throw OutputError(fmt::format("output {} is one of the run's inputs", target.string()));
    }
  }
  for (const Output& o : files_) {
    if (same_file(o.real, r.real)) {
      throw OutputError(fmt::format("output {} is named twice (also as {})", target.string(), o.target.string()));
    }
  }
  fs::path temp;
  if (r.direct) {
    std::error_code ec;
    temp = fs::temp_directory_path(ec) / fmt::format("fcomb-{}-{}.tmp", ::getpid(), g_counter++);
    if (ec) throw OutputError(fmt::format("no temporary folder for {}: {}", target.string(), ec.message()));
  } else {
    const fs::path parent = r.real.parent_path();
    // Remember which folders this run creates, so a failed run can take them away again.
    std::vector<fs::path> missing;
    std::error_code ec;
    for (fs::path p = parent; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
      missing.push_back(p);
      if (p == p.parent_path()) break;
    }
    fs::create_directories(parent, ec);
    if (ec) throw OutputError(fmt::format("cannot create folder {}: {}", parent.string(), ec.message()));
    for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
      put(g_folders, *it);
      created_folders_.push_back(*it);
    }
    temp = temporary_beside(r.real);
  }
  register_temporary(temp);
  files_.push_back({target, r.real, temp, r.direct});
  if (const int err = write_new_file(temp, {})) {
    throw OutputError(fmt::format("cannot write {}: {}", target.string(), errno_text(err)));
  }
  return temp;
}

void StagedOutputs::write(const fs::path& target, std::string_view bytes) {
  const Output* o = find(target);
  const fs::path temp = o ? o->temp : stage(target);
  if (const int err = write_new_file(temp, bytes)) {
    throw OutputError(fmt::format("cannot write {}: {}", target.string(), errno_text(err)));
  }
}

void StagedOutputs::commit() {
  if (committed_) return;
  // Every target once more: a folder or device that appeared while the run worked is caught before any rename.
  for (const Output& o : files_) {
    if (!o.direct) resolve_target(o.real);
  }
  // Hard links to the old contents, so a rename that fails later can put every replaced target back.
  std::vector<fs::path> backups(files_.size());
  auto drop_backups = [&] {
    for (const fs::path& b : backups) {
      if (!b.empty()) {
        ::unlink(b.c_str());
        unregister_temporary(b);
      }
    }
  };
  for (std::size_t i = 0; i < files_.size(); ++i) {
    const Output& o = files_[i];
    std::error_code ec;
    if (o.direct || !fs::exists(o.real, ec)) continue;
    fs::path b = temporary_beside(o.real);
    register_temporary(b);
    if (::link(o.real.c_str(), b.c_str()) == 0) {
      backups[i] = b;
    } else {
      unregister_temporary(b);  // no hard links here: the rename is still atomic per file
    }
  }
  for (std::size_t i = 0; i < files_.size(); ++i) {
    const Output& o = files_[i];
    if (o.direct) continue;
    if (::rename(o.temp.c_str(), o.real.c_str()) != 0) {
      const std::string what = fmt::format("cannot move {} into place: {}", o.target.string(), errno_text(errno));
      for (std::size_t j = 0; j < i; ++j) {
        const Output& done = files_[j];
        if (done.direct) continue;
        if (!backups[j].empty()) {
          ::rename(backups[j].c_str(), done.real.c_str());
        } else {
          ::unlink(done.real.c_str());
        }
      }
      drop_backups();
      files_.erase(files_.begin(), files_.begin() + static_cast<std::ptrdiff_t>(i));  // renamed away: no temp left
      throw OutputError(what);  // the destructor removes the remaining temporaries
    }
    unregister_temporary(o.temp);
  }
  drop_backups();
  committed_ = true;
  for (const fs::path& f : created_folders_) take(g_folders, f);  // they hold the results now
  // The streams and FIFOs last, once every file is in place: they cannot be taken back.
  for (const Output& o : files_) {
    if (!o.direct) continue;
    const std::string bytes = read_all(o.temp);
    ::unlink(o.temp.c_str());
    unregister_temporary(o.temp);
    if (const int err = write_direct(o.real, bytes)) {
      throw OutputError(fmt::format("cannot write {}: {}", o.target.string(), errno_text(err)));
    }
  }
}

void StagedOutputs::roll_back() noexcept {
  for (const Output& o : files_) {
    ::unlink(o.temp.c_str());
    unregister_temporary(o.temp);
  }
  // Innermost first; a folder something else has written into meanwhile is not empty and stays.
  std::error_code ec;
  for (auto it = created_folders_.rbegin(); it != created_folders_.rend(); ++it) {
    fs::remove(*it, ec);
    take(g_folders, *it);
  }
}

void install_process_guards() {
  // A file size limit (ulimit -f) sends SIGXFSZ, whose default ends the process with no message and leaves the
  // temporaries; ignored, the write fails with EFBIG and is reported and cleaned up like any other write error.
  std::signal(SIGXFSZ, SIG_IGN);
  install_signal_cleanup();
}

ScratchFolder::ScratchFolder(std::string_view prefix) {
  std::error_code ec;
  const fs::path base = fs::temp_directory_path(ec);
  if (ec) throw OutputError(fmt::format("no temporary folder: {}", ec.message()));
  std::string pattern = (base / fmt::format("{}-XXXXXX", prefix)).string();
  if (!::mkdtemp(pattern.data())) {
    throw OutputError(fmt::format("cannot create a scratch folder in {}: {}", base.string(), errno_text(errno)));
  }
  path_ = pattern;
  put(g_trees, path_);
}

ScratchFolder::~ScratchFolder() {
  std::error_code ec;
  fs::remove_all(path_, ec);
  take(g_trees, path_);
}

void register_child(pid_t pid) {
  install_signal_cleanup();
  for (auto& slot : g_children) {
    pid_t expected = 0;
    if (slot.compare_exchange_strong(expected, pid)) return;
  }
}

void unregister_child(pid_t pid) noexcept {
  for (auto& slot : g_children) {
    pid_t expected = pid;
    if (slot.compare_exchange_strong(expected, 0)) return;
  }
}

void write_file_atomically(const fs::path& path, std::string_view text) {
  StagedOutputs out;
  out.write(path, text);
  out.commit();
}

void write_bytes_checked(const fs::path& path, std::string_view bytes) {
  if (const int err = write_new_file(path, bytes)) {
    std::error_code ec;
    fs::remove(path, ec);
    throw OutputError(fmt::format("cannot write {}: {}", path.string(), errno_text(err)));
  }
}

}  // namespace fcomb::io
