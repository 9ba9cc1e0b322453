#include "cli/exit_codes.hpp"

#include <cstdio>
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
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fcomb: internal error: %s\n", e.what());
    return kExitCheckFailed;
  } catch (...) {
    std::fprintf(stderr, "fcomb: internal error: an exception that is not a std::exception\n");
    return kExitCheckFailed;
  }
}

int run_guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (...) {
    return exit_code_for(std::current_exception());
  }
}

}  // namespace fcomb::cli
