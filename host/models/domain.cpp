#include "domain.hpp"

#include <cmath>

#include <fmt/format.h>

namespace fcomb {

void require_shininess(double n, double lo, double hi, const std::string& what) {
  if (!std::isfinite(n) || n < lo || n > hi) {
    throw DomainError(fmt::format("{}: shininess n = {} is outside [{}, {}]", what, n, lo, hi));
  }
}

}  // namespace fcomb
