#include "source_distance.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "models/connect.hpp"
#include "models/model.hpp"
#include "models/domain.hpp"
#include "models/f_kub.hpp"
#include "models/f_kub2.hpp"
#include "models/lobe_variable.hpp"

namespace fcomb {
namespace {

SourceDistanceRow cubic_distance(const char* item, Model m, CoeffSource s, double n) {
  const ModelInstance exact(m, n, CoeffSource::exact), other(m, n, s);
  const CubicCoefficients &ke = *exact.cubic(), &ko = *other.cubic();
  SourceDistanceRow r{item, n};
  const double scale = std::max({std::abs(ke.A), std::abs(ke.B), std::abs(ke.C)});
  for (auto [e, o] : {std::pair{ke.A, ko.A}, {ke.B, ko.B}, {ke.C, ko.C}}) {
    r.coeff_rel = std::max(r.coeff_rel, std::abs(o - e) / scale);
  }
  // Stop just short of the nearer tail: at the cut itself, rounding in c -> u decides which side a point lands.
  const double u_end = std::min(ke.u_tail, ko.u_tail) * (1.0 - 1e-9);
  constexpr int kSteps = 32768;
  for (int i = 0; i <= kSteps; ++i) {
    const double c = 1.0 - (u_end * i / kSteps) / n;
    r.function_abs = std::max(r.function_abs, std::abs(other(c) - exact(c)));
  }
  r.tail_shift_u = std::abs(ko.u_tail - ke.u_tail);
  return r;
}

double degrees(double rad) { return rad * 180.0 / std::numbers::pi; }

}  // namespace

std::vector<SourceDistanceRow> source_distances(const std::vector<double>& ns) {
  std::vector<SourceDistanceRow> rows;
  for (double n : ns) {
    // F_KUB's exact tail (u_tail) is taken from each source's own polynomial, so the function distance includes
    // any shift of the tail point.
    rows.push_back(cubic_distance("f_kub paper_closed_form", Model::f_kub, CoeffSource::paper_closed_form, n));
    rows.push_back(cubic_distance("f_kub2 paper_closed_form", Model::f_kub2, CoeffSource::paper_closed_form, n));
    if (n < kPaperFitMinN || n > kPaperFitMaxN) continue;
    rows.push_back(cubic_distance("f_kub2 paper_fit", Model::f_kub2, CoeffSource::paper_fit, n));
    const auto exact_u = connect_u_exact(f_kub2_coefficients(n, CoeffSource::exact));
    const auto fit_u = connect_u_exact(f_kub2_coefficients(n, CoeffSource::paper_fit));
    if (!exact_u || !fit_u) continue;
    const double exact_angle = angle_from_u(*exact_u, n), fit_angle = angle_from_u(*fit_u, n);
    const double precise = connect_angle_paper_precise(n), simplified = connect_angle_paper_simplified(n);
    rows.push_back({"connect paper_precise", n, 0, 0, 0, degrees(std::abs(precise - exact_angle))});
    rows.push_back({"connect paper_simplified", n, 0, 0, 0, degrees(std::abs(simplified - exact_angle))});
    rows.push_back({"connect paper_precise vs root with paper_fit coefficients", n, 0, 0, 0,
                    degrees(std::abs(precise - fit_angle))});
    rows.push_back({"connect paper_simplified vs paper_precise", n, 0, 0, 0, degrees(std::abs(simplified - precise))});
  }
  return rows;
}

}  // namespace fcomb
