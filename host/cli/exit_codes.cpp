#include "cli/exit_codes.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <new>
#include <stdexcept>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "fcomb/vk/error.hpp"
#include "io/input_failure.hpp"
#include "models/domain.hpp"

namespace fcomb::cli {
namespace {

int bad_input(const std::exception& e) {
  std::fprintf(stderr, "fcomb: error: %s\n", printable(e.what()).c_str());
  return kExitBadInput;
}

}  // namespace

// Messages quote the input (paths, names from a scene): bytes that are not valid UTF-8, and control characters
// (a newline would break the one-line promise), are written as \xNN so the terminal shows what the file holds.
std::string printable(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size();) {
    const auto b = static_cast<unsigned char>(s[i]);
    const std::size_t len = b < 0x80 ? 1 : (b >> 5) == 0x6 ? 2 : (b >> 4) == 0xE ? 3 : (b >> 3) == 0x1E ? 4 : 0;
    bool ok = len > 0 && i + len <= s.size() && !(len == 1 && (b < 0x20 || b == 0x7F));
    for (std::size_t k = 1; ok && k < len; ++k) ok = (static_cast<unsigned char>(s[i + k]) >> 6) == 0x2;
    if (ok && len == 2) ok = b >= 0xC2;  // no overlong two-byte forms
    if (ok) {
      out.append(s.substr(i, len));
      i += len;
    } else {
      out += fmt::format("\\x{:02X}", b);
      ++i;
    }
  }
  return out;
}

int exit_code_for(std::exception_ptr error) {
  try {
    std::rethrow_exception(error);
  } catch (const DomainError& e) {
    return bad_input(e);
  } catch (const vk::UnsupportedError& e) {
    return bad_input(e);
  } catch (const io::InputFailure& e) {
    // Every layer's bad-input type derives from it: scenes, images, outputs, devices, windows.
    return bad_input(e);
  } catch (const std::bad_alloc&) {
    // A request larger than the host can hold: the input asked too much, one line and no partial output.
    std::fprintf(stderr, "fcomb: error: not enough host memory for this request\n");
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fcomb: internal error: %s\n", printable(e.what()).c_str());
    return kExitCheckFailed;
  } catch (...) {
    std::fprintf(stderr, "fcomb: internal error: an exception that is not a std::exception\n");
    return kExitCheckFailed;
  }
}

int run_guarded(const std::function<int()>& body) {
  int rc = kExitOk;
  try {
    rc = body();
  } catch (...) {
    rc = exit_code_for(std::current_exception());
  }
  // Results printed to stdout (coeffs, the tables) are outputs too: a full disk or closed pipe must not pass.
  // A run that already failed has said why in its one line; a lost stdout does not add a second.
  if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
    const int err = errno;
    if (rc != kExitOk) return rc;
    std::fprintf(stderr, "fcomb: error: cannot write to standard output: %s\n", std::strerror(err));
    return kExitBadInput;
  }
  return rc;
}

}  // namespace fcomb::cli
