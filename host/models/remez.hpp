// Remez exchange: the minimax (best uniform) polynomial of low degree for a smooth function on [a, b], optionally
// with its value pinned at one endpoint. Used on the host to fit the minimax F_COMB (f_comb_minimax.hpp).
#pragma once

#include <functional>
#include <span>
#include <vector>

namespace fcomb {

// Which endpoint, if any, has a prescribed value P(endpoint) = pin_value.
enum class RemezPin { none, left, right };

struct RemezOptions {
  RemezPin pin = RemezPin::none;
  double pin_value = 0.0;
  // Warm start: the reference as fractions (x - a) / (b - a) in [0, 1], increasing, of the size the problem
  // needs (degree + 2 unpinned, degree + 1 pinned); anything else falls back to Chebyshev extrema.
  std::vector<double> reference;
  int max_iterations = 40;
  // Converged when max error - levelled error <= tolerance * max error (+ 1e-15 absolute, for exact fits).
  double tolerance = 1e-6;
  // Dense samples per reference point used to find the error's extrema (then refined by Brent's method).
  int samples_per_point = 24;
};

struct RemezResult {
  std::vector<double> coefficients;  // P(x) = sum_k coefficients[k] x^k (monomials in x itself)
  double levelled_error = 0.0;       // |h| of the last solve
  double max_error = 0.0;            // max |f - P| over [a, b], from the located extrema
  std::vector<double> reference;     // final reference, as fractions of [a, b] (feed back as a warm start)
  int iterations = 0;
  bool converged = false;  // false: iteration cap or a failed solve; the best iterate found is returned
};

// The minimax polynomial of degree `degree` (0..12; >= 1 when pinned) for f on [a, b] (a < b, finite), f
// continuous and finite there. Throws std::invalid_argument on bad arguments; otherwise never throws and never
// returns NaN coefficients: it keeps the iterate with the smallest max error, and if no solve succeeds at all
// (f not finite on the reference) returns P = pin_value (or 0) with max_error = +inf, converged = false.
// Coefficients are monomials in x, so keep [a, b] O(1) in size and distance from 0 (as u is in the lobe models).
RemezResult remez(const std::function<double(double)>& f, int degree, double a, double b,
                  const RemezOptions& options = {});

// sum_k c[k] x^k by Horner's rule.
double horner(std::span<const double> c, double x);

}  // namespace fcomb
