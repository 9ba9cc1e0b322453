// The one base of every error that is the input's or the environment's fault, not a bug: a malformed scene, a bad
// option, an unwritable output, a device or window that cannot be had. The CLI turns any of them into one line on
// stderr and exit 2 (cli/exit_codes.cpp) without knowing which layer threw it, so it includes no layer's headers.
#pragma once

#include <stdexcept>

namespace fcomb::io {

class InputFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace fcomb::io
