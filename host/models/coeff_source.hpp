// Where a cubic's coefficients and F_COMB's junction come from: an exact solve, the paper's printed formulas, or
// (per_pixel_fit) fcomb's fits of the minimax F_COMB as functions of n.
#pragma once

#include <optional>
#include <string_view>

namespace fcomb {

enum class CoeffSource {
  exact,              // the interpolation system solved in double
  paper_closed_form,  // the printed A, B, C / A2, B2, C2 formulas (sec. 2 and 3), evaluated literally
  paper_fit,          // the printed power-of-two polynomials in n, valid for n in [5, 256] (F_KUB2's: F_KUB2, F_COMB)
  per_pixel_fit,      // the minimax F_COMB's per-pixel functions of n (f_comb_minimax_pp.hpp; minimax F_COMB only)
};

enum class ConnectSource {
  exact,             // root of F_KV = F_KUB2 for the coefficients in use
  paper_precise,     // the printed closed-form acos(...) formulas, n in [5, 256]
  paper_simplified,  // the printed power-of-two polynomial in n, n in [5, 256]
};

std::string_view to_string(CoeffSource s);
std::string_view to_string(ConnectSource s);
std::optional<CoeffSource> parse_coeff_source(std::string_view s);
std::optional<ConnectSource> parse_connect_source(std::string_view s);

// The connect source that belongs with a coefficient source when the caller names none.
ConnectSource default_connect_source(CoeffSource s);

}  // namespace fcomb
