// Shininess domain rules shared by every model and coefficient source.
// Invalid input is reported by throwing fcomb::DomainError; nothing returns a silent wrong value.
#pragma once

#include <stdexcept>
#include <string>

namespace fcomb {

// The one error type for bad numeric input (n outside a source's validity, NaN, inf).
// Errors are exceptions throughout the host library; the CLI maps them to exit code 2.
class DomainError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Exact sources accept n in [1, 10000]: below 1 the lobe is no longer a highlight, and engines cap
// shininess far below 10000 (PlayCanvas 2048, bgfx 4096, Lazarov 2011 8192; shared/notes/shading-anchors.md).
inline constexpr double kMinShininess = 1.0;
inline constexpr double kMaxShininess = 10000.0;

// The paper's power-of-two fits and "precise" connect formulas were fitted on n in [5, 256] (paper, sec. 3).
inline constexpr double kPaperFitMinN = 5.0;
inline constexpr double kPaperFitMaxN = 256.0;

// Throws DomainError unless lo <= n <= hi and n is finite; `what` names the caller in the message.
void require_shininess(double n, double lo, double hi, const std::string& what);

}  // namespace fcomb
