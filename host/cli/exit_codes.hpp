// Exit codes shared by every fcomb subcommand and tool.
#pragma once

namespace fcomb::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitCheckFailed = 1;  // a conformance or reproduction check failed
inline constexpr int kExitBadInput = 2;     // bad usage, bad numbers, unreadable or unwritable files

}  // namespace fcomb::cli
