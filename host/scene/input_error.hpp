// The renderer's one error type for bad input: an unreadable or malformed scene, an option the device cannot honour.
// An io::InputFailure, so the CLI turns it into a one-line message and exit code 2; everything else is a bug.
#pragma once

#include "io/input_failure.hpp"

namespace fcomb::render {

class InputError : public io::InputFailure {
 public:
  using io::InputFailure::InputFailure;
};

}  // namespace fcomb::render
