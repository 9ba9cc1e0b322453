#include "output_files.hpp"

#include <cstdio>
#include <fstream>
#include <system_error>

#include <unistd.h>

#include <fmt/format.h>

namespace fcomb::cli {

void write_file_atomically(const std::filesystem::path& path, std::string_view text) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path parent = path.parent_path();
  if (!parent.empty()) {
    fs::create_directories(parent, ec);
    if (ec) throw OutputError(fmt::format("cannot create folder {}: {}", parent.string(), ec.message()));
  }
  const fs::path tmp = fs::path(path).concat(fmt::format(".tmp{}", ::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw OutputError(fmt::format("cannot write {}", tmp.string()));
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.flush();
    if (!out) {
      out.close();
      fs::remove(tmp, ec);
      throw OutputError(fmt::format("cannot write {} (disk full?)", path.string()));
    }
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw OutputError(fmt::format("cannot move {} into place: {}", path.string(), ec.message()));
  }
}

}  // namespace fcomb::cli
