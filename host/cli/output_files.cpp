#include "output_files.hpp"

#include <algorithm>
#include <fstream>
#include <system_error>

#include <unistd.h>

#include <fmt/format.h>

namespace fcomb::cli {

namespace fs = std::filesystem;

StagedOutputs::~StagedOutputs() {
  if (!committed_) roll_back();
}

fs::path StagedOutputs::stage(const fs::path& target) {
  if (committed_) throw std::logic_error("StagedOutputs::stage after commit");
  for (const auto& [tmp, staged_target] : files_) {
    if (staged_target == target) return tmp;
  }
  const fs::path parent = target.parent_path();
  if (!parent.empty()) {
    // Remember which folders this run creates, so a failed run can take them away again.
    std::vector<fs::path> missing;
    std::error_code ec;
    for (fs::path p = parent; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
      missing.push_back(p);
      if (p == p.parent_path()) break;
    }
    fs::create_directories(parent, ec);
    if (ec) throw OutputError(fmt::format("cannot create folder {}: {}", parent.string(), ec.message()));
    created_folders_.insert(created_folders_.end(), missing.rbegin(), missing.rend());
  }
  fs::path tmp = fs::path(target).concat(fmt::format(".tmp{}", ::getpid()));
  if (!std::ofstream(tmp, std::ios::binary | std::ios::trunc)) {
    throw OutputError(fmt::format("cannot write {}", target.string()));
  }
  files_.emplace_back(tmp, target);
  return tmp;
}

void StagedOutputs::write_text(const fs::path& target, std::string_view text) {
  const fs::path tmp = stage(target);
  std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
  if (!out) throw OutputError(fmt::format("cannot write {}", target.string()));
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.flush();
  if (!out) throw OutputError(fmt::format("cannot write {} (disk full?)", target.string()));
}

void StagedOutputs::commit() {
  if (committed_) return;
  for (std::size_t i = 0; i < files_.size(); ++i) {
    std::error_code ec;
    fs::rename(files_[i].first, files_[i].second, ec);
    if (ec) {
      const std::string what = fmt::format("cannot move {} into place: {}", files_[i].second.string(), ec.message());
      files_.erase(files_.begin(), files_.begin() + static_cast<std::ptrdiff_t>(i));  // those are in place: keep
      created_folders_.clear();
      throw OutputError(what);  // the destructor removes the rest
    }
  }
  committed_ = true;
}

void StagedOutputs::roll_back() noexcept {
  std::error_code ec;
  for (const auto& [tmp, target] : files_) fs::remove(tmp, ec);
  // Innermost first; a folder something else has written into meanwhile is not empty and stays.
  for (auto it = created_folders_.rbegin(); it != created_folders_.rend(); ++it) fs::remove(*it, ec);
}

void write_file_atomically(const fs::path& path, std::string_view text) {
  StagedOutputs out;
  out.write_text(path, text);
  out.commit();
}

}  // namespace fcomb::cli
