#include "cli/exit_codes.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <new>
#include <stdexcept>

#include "cli/output_files.hpp"
#include "cli/vulkan_session.hpp"
#include "fcomb/vk/error.hpp"
#include "models/domain.hpp"
#include "render/image_output.hpp"
#include "render/input_error.hpp"
#include "view/window.hpp"

namespace fcomb::cli {
namespace {

int bad_input(const std::exception& e) {
  std::fprintf(stderr, "fcomb: error: %s\n", e.what());
  return kExitBadInput;
}

}  // namespace

int exit_code_for(std::exception_ptr error) {
  try {
    std::rethrow_exception(error);
  } catch (const DomainError& e) {
    return bad_input(e);
  } catch (const DeviceSetupError& e) {
    return bad_input(e);
  } catch (const vk::UnsupportedError& e) {
    return bad_input(e);
  } catch (const OutputError& e) {
    return bad_input(e);
  } catch (const render::InputError& e) {
    return bad_input(e);
  } catch (const render::ImageWriteError& e) {
    return bad_input(e);
  } catch (const view::WindowError& e) {
    return bad_input(e);
  } catch (const std::bad_alloc&) {
    // A request larger than the host can hold: the input asked too much, one line and no partial output.
    std::fprintf(stderr, "fcomb: error: not enough host memory for this request\n");
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fcomb: internal error: %s\n", e.what());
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
  if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
    const int err = errno;
    std::fprintf(stderr, "fcomb: error: cannot write to standard output: %s\n", std::strerror(err));
    return rc == kExitOk ? kExitBadInput : rc;
  }
  return rc;
}

}  // namespace fcomb::cli
