// The renderer's one error type for bad input: an unreadable or malformed scene, an option the device cannot honour.
// The render and compare commands turn it into a one-line message and exit code 2; everything else is a bug.
#pragma once

#include <stdexcept>

namespace fcomb::render {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace fcomb::render
