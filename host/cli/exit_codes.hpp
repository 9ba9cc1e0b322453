// Exit codes shared by every fcomb subcommand and tool, and the one mapping of errors to them.
#pragma once

#include <exception>
#include <functional>
#include <string>
#include <string_view>

namespace fcomb::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitCheckFailed = 1;  // a conformance or reproduction check failed
inline constexpr int kExitBadInput = 2;     // bad usage, bad numbers, unreadable or unwritable files

// What an error of any subcommand becomes: one line on stderr and an exit code. Bad input gives kExitBadInput and
// "fcomb: error: <what>": fcomb::DomainError (numbers and options), DeviceSetupError (no driver, no matching device,
// a failed set-up), vk::UnsupportedError (a capability the device or the window's surface lacks), io::OutputError,
// render::InputError (a bad scene, an option the device cannot honour), render::ImageWriteError and
// view::WindowError (no display). Anything else is a bug: "fcomb: internal error: <what>", kExitCheckFailed.
// Which Vulkan failures are bad input is decided where they are thrown (open_session, the vk layer's
// UnsupportedError), not from a VkResult here.
int exit_code_for(std::exception_ptr error);
// `s` with every byte that is not part of valid UTF-8, and every control character, written as \xNN: messages
// quote the input, and a raw byte or newline from a file name or scene would garble the one-line error.
std::string printable(std::string_view s);

// Runs a subcommand's body; what it throws goes through exit_code_for.
int run_guarded(const std::function<int()>& body);

}  // namespace fcomb::cli
