// The Remez solver on known cases, and the minimax F_COMB: its error target, shape constraints, table and domain.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "models/domain.hpp"
#include "models/f_comb_minimax.hpp"
#include "models/remez.hpp"

namespace fcomb {
namespace {

// Brute force: the error f - P on a dense grid must reach the reported max, and equioscillate (alternating
// signs, |e| within rel of the max) at `points` points.
void expect_equioscillation(const std::function<double(double)>& f, const RemezResult& r, double a, double b,
                            int points, double rel) {
  constexpr int kGrid = 200000;
  double max_err = 0.0;
  std::vector<double> e(kGrid + 1);
  for (int i = 0; i <= kGrid; ++i) {
    const double x = a + (b - a) * i / kGrid;
    e[i] = f(x) - horner(r.coefficients, x);
    max_err = std::max(max_err, std::abs(e[i]));
  }
  EXPECT_NEAR(max_err, r.max_error, 1e-9 * max_err + 1e-15);
  EXPECT_NEAR(r.levelled_error, r.max_error, 1e-6 * r.max_error);
  // Greedy count of alternating near-extremal points.
  int count = 0;
  double last_sign = 0.0;
  for (double v : e) {
    if (std::abs(v) < (1.0 - rel) * max_err) continue;
    const double s = v > 0 ? 1.0 : -1.0;
    if (s != last_sign) ++count, last_sign = s;
  }
  EXPECT_GE(count, points);
}

TEST(Remez, MinimaxLineForExpOnUnitInterval) {
  const auto r = remez([](double x) { return std::exp(x); }, 1, 0.0, 1.0);
  // Closed form: slope e - 1, interior extremum at x* = ln(e - 1), h = (1 - (e - 1) + (e - 1) x*) / 2.
  const double m = std::numbers::e - 1.0, h = 0.5 * (1.0 - m + m * std::log(m));
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.max_error, h, 1e-9);
  EXPECT_NEAR(h, 0.10593, 1e-5);
  EXPECT_NEAR(r.coefficients[1], m, 1e-8);
}

TEST(Remez, CubicForDecayingExpEquioscillatesAtFivePoints) {
  auto f = [](double x) { return std::exp(-x); };
  const auto r = remez(f, 3, 0.0, 2.0);
  EXPECT_TRUE(r.converged);
  expect_equioscillation(f, r, 0.0, 2.0, 5, 1e-5);
}

TEST(Remez, ChebyshevMonomialCase) {
  // The best cubic for x^4 on [-1, 1] leaves T_4 / 8: error 1/8 exactly.
  const auto r = remez([](double x) { return x * x * x * x; }, 3, -1.0, 1.0);
  EXPECT_NEAR(r.max_error, 0.125, 1e-10);
  EXPECT_NEAR(r.coefficients[2], 1.0, 1e-9);  // x^4 - T_4/8 = x^2 - 1/8
  EXPECT_NEAR(r.coefficients[0], -0.125, 1e-9);
}

TEST(Remez, PinnedEndpointsHoldExactlyAndEquioscillate) {
  auto f = [](double x) { return std::exp(-x); };
  RemezOptions left;
  left.pin = RemezPin::left;
  left.pin_value = 1.0;
  const auto q = remez(f, 2, 0.0, 1.5, left);
  EXPECT_EQ(q.coefficients[0], 1.0);
  expect_equioscillation(f, q, 0.0, 1.5, 3, 1e-5);

  RemezOptions right;
  right.pin = RemezPin::right;
  right.pin_value = std::exp(-3.0);
  const auto p = remez(f, 3, 1.0, 3.0, right);
  EXPECT_NEAR(horner(p.coefficients, 3.0), std::exp(-3.0), 1e-15);
  expect_equioscillation(f, p, 1.0, 3.0, 4, 1e-5);
}

TEST(Remez, NeverNaNAndRejectsBadArguments) {
  RemezOptions capped;
  capped.max_iterations = 1;
  capped.reference = {0.9, 0.1, 0.5};  // not increasing: ignored
  const auto r = remez([](double x) { return std::abs(x); }, 4, -1.0, 1.0, capped);
  for (double c : r.coefficients) EXPECT_TRUE(std::isfinite(c));
  EXPECT_TRUE(std::isfinite(r.max_error));
  // Non-smooth: still converges to the known E_4(|x|) ~ 0.0676.
  const auto a = remez([](double x) { return std::abs(x); }, 4, -1.0, 1.0);
  EXPECT_NEAR(a.max_error, 0.0676, 1e-3);
  // f not finite anywhere: no NaN coefficient, infinite error, not converged.
  const auto bad = remez([](double) { return std::numeric_limits<double>::quiet_NaN(); }, 2, 0.0, 1.0);
  for (double c : bad.coefficients) EXPECT_TRUE(std::isfinite(c));
  EXPECT_FALSE(bad.converged);

  auto f = [](double x) { return x; };
  EXPECT_THROW(remez(f, 1, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(remez(f, -1, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(remez(f, 1, 0.0, std::numeric_limits<double>::infinity()), std::invalid_argument);
  RemezOptions pinned;
  pinned.pin = RemezPin::left;
  EXPECT_THROW(remez(f, 0, 0.0, 1.0, pinned), std::invalid_argument);
}

// Every integer n in [5, 50], then 170 log-spaced values up to 1000 (and the band edges).
std::vector<double> target_shininess() {
  std::vector<double> ns;
  for (int n = 5; n <= 50; ++n) ns.push_back(n);
  for (int i = 1; i <= 170; ++i) ns.push_back(50.0 * std::pow(20.0, i / 170.0));
  for (double n : {5.5, 9.999, 31.999, 99.999, 255.5, 256.0, 256.5, 999.999}) ns.push_back(n);
  return ns;
}

// |F - c^n| on a grid independent of the fit's own: 20000 u quasi-random (golden-ratio sequence) over the lobe,
// u in [0, min(n, 15)], plus 2000 cosines uniform in [0, 1] for the far tail. Evaluated through the cosine
// interface, against std::pow.
double independent_error(const MinimaxFcomb& m) {
  double e = 0.0;
  const double span = std::min(m.n, 15.0);
  auto check = [&](double c) { e = std::max(e, std::abs(minimax_fcomb(c, m) - std::pow(c, m.n))); };
  for (int i = 0; i < 20000; ++i) check(1.0 - span * std::fmod(0.5 + i * 0.6180339887498949, 1.0) / m.n);
  for (int i = 0; i <= 2000; ++i) check(i / 2000.0);
  return e;
}

TEST(MinimaxFcomb, ErrorTargetOnFiveToThousand) {
  const auto ns = target_shininess();
  ASSERT_GE(ns.size(), 200u);
  for (double n : ns) {
    const auto m = fit_minimax_fcomb(n);
    const double e = independent_error(m);
    // The README's bound: max abs error <= 0.0052 for every n.
    EXPECT_LE(e, 0.0052) << n;
    EXPECT_LE(m.max_error, 0.0052) << n;
    // The reported E is what the model does: the independent grid does not find more (within its 1e-7 bound).
    EXPECT_LE(e, m.max_error + 1e-7) << n;
    EXPECT_GE(e, m.max_error - 1e-4) << n;
    // The minimax structure: q and p err by +-E at the junction (jump <= 2E); the tail error f(u_t) = E means p
    // reaches 0 there, so the tail is continuous.
    EXPECT_LE(m.junction_jump, 2.0 * m.max_error + 1e-9) << n;
    EXPECT_LE(m.tail_jump, 1e-6) << n;
  }
}

TEST(MinimaxFcomb, OtherBandsAndLargeNLimit) {
  for (double n : {1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.99}) {
    const auto m = fit_minimax_fcomb(n);
    EXPECT_LE(independent_error(m), 0.002) << n;
  }
  // Integer n <= 2: the lobe is the quadratic itself (the tail root stops within 1e-9 of u = n).
  EXPECT_LE(fit_minimax_fcomb(1.0).max_error, 1e-9);
  EXPECT_LE(fit_minimax_fcomb(2.0).max_error, 1e-9);
  for (double n : {1001.0, 2048.0, 4096.0, 8192.0, 10000.0}) {
    EXPECT_LE(independent_error(fit_minimax_fcomb(n)), 0.0052) << n;
  }
  // The README's values at n = 5 and n = 80, to the printed two digits.
  EXPECT_NEAR(fit_minimax_fcomb(5.0).max_error, 0.0018, 0.00005);
  EXPECT_NEAR(fit_minimax_fcomb(80.0).max_error, 0.0050, 0.00005);
  // n -> inf fits e^-u: E = 0.005191 (Remez's equioscillation value), approached from below.
  EXPECT_NEAR(fit_minimax_fcomb(10000.0).max_error, 0.005189, 2e-6);
}

TEST(MinimaxFcomb, ExactPeakDecreasingQuadraticAndUnitRange) {
  std::vector<double> ns = target_shininess();
  for (double n : {1.0, 1.3, 2.0, 3.0, 4.2, 2000.0, 10000.0}) ns.push_back(n);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (double n : ns) {
    const auto m = fit_minimax_fcomb(n);
    EXPECT_EQ(m.q[0], 1.0);
    EXPECT_EQ(minimax_fcomb(1.0, m), 1.0) << n;
    EXPECT_LE(m.q[1], 0.0) << n;
    EXPECT_LE(m.q[1] + 2.0 * m.q[2] * m.u_junction, 0.0) << n;  // q' is linear: <= 0 at both ends of [0, u_j]
    EXPECT_GT(m.u_junction, 0.0);
    EXPECT_LT(m.u_junction, m.u_tail);
    EXPECT_LE(m.u_tail, m.n);
    // The shader does not clamp at 1: the unclamped pieces must already stay in [0, 1].
    for (int i = 0; i <= 4000; ++i) {
      const double u = m.u_tail * i / 4000.0;
      const double raw = u <= m.u_junction ? m.q[0] + u * (m.q[1] + u * m.q[2])
                                           : std::max(m.b[0] + u * (m.b[1] + u * (m.b[2] + u * m.b[3])), 0.0);
      EXPECT_LE(raw, 1.0) << n << " u=" << u;
      EXPECT_GE(raw, 0.0) << n << " u=" << u;
    }
    for (double c : {-1.0, -0.0, 0.0, 1e-300, 0.5, 1.0 - 1e-12, 1.0 + 1e-7, 2.0, nan, inf, -inf}) {
      const double F = minimax_fcomb(c, m);
      EXPECT_TRUE(F >= 0.0 && F <= 1.0) << n << " c=" << c;
    }
  }
}

TEST(MinimaxFcomb, ReferenceSemanticsMatchTheShader) {
  const auto m = fit_minimax_fcomb(80.0);
  auto p = [&](double u) { return m.b[0] + u * (m.b[1] + u * (m.b[2] + u * m.b[3])); };
  EXPECT_EQ(minimax_fcomb_u(m.u_junction, m), m.q[0] + m.u_junction * (m.q[1] + m.u_junction * m.q[2]));
  const double after = std::nextafter(m.u_junction, 10.0);
  EXPECT_EQ(minimax_fcomb_u(after, m), std::max(p(after), 0.0));
  EXPECT_EQ(minimax_fcomb_u(m.u_tail, m), 0.0);
  EXPECT_EQ(minimax_fcomb_u(std::numeric_limits<double>::quiet_NaN(), m), 0.0);
  EXPECT_EQ(minimax_fcomb(0.0, m), 0.0);
  EXPECT_NEAR(m.junction_jump, std::abs(minimax_fcomb_u(m.u_junction, m) - p(m.u_junction)), 1e-15);
}

TEST(MinimaxFcomb, TableWithinItsAddedErrorOfTheDirectFit) {
  // Dense n over the table's range, off the nodes.
  for (int i = 0; i <= 400; ++i) {
    const double n = kMinimaxTableMinN * std::pow(kMinimaxTableMaxN / kMinimaxTableMinN, (i + 0.37) / 401.0);
    const auto t = minimax_fcomb_from_table(n), d = fit_minimax_fcomb(n);
    EXPECT_LE(t.max_error, d.max_error + kMinimaxTableAddedError) << n;
    EXPECT_LE(independent_error(t), d.max_error + kMinimaxTableAddedError + 1e-7) << n;
    EXPECT_EQ(t.q[0], 1.0);
    EXPECT_LE(t.q[1] + 2.0 * t.q[2] * t.u_junction, 0.0) << n;
  }
  // The stored table is what the fit gives at the nodes now (12 digits stored).
  for (int i = 0; i < kMinimaxTableNodes; ++i) {
    const double n = minimax_table_node_n(i);
    const auto t = minimax_fcomb_from_table(n), d = fit_minimax_fcomb(n);
    for (int k = 1; k < 3; ++k) EXPECT_NEAR(t.q[k], d.q[k], 1e-9) << n;
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(t.b[k], d.b[k], 1e-9) << n;
    EXPECT_NEAR(t.u_junction, d.u_junction, 1e-9) << n;
    EXPECT_NEAR(t.u_tail, d.u_tail, 1e-9) << n;
  }
  EXPECT_EQ(minimax_table_node_n(0), kMinimaxTableMinN);
  EXPECT_EQ(minimax_table_node_n(kMinimaxTableNodes - 1), kMinimaxTableMaxN);
}

TEST(MinimaxFcomb, DomainErrors) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (double n : {0.0, -5.0, 0.999, 10000.5, nan, inf, -inf}) {
    EXPECT_THROW(fit_minimax_fcomb(n), DomainError) << n;
  }
  for (double n : {4.999, 10000.5, nan, inf}) {
    EXPECT_THROW(minimax_fcomb_from_table(n), DomainError) << n;
  }
  EXPECT_NO_THROW(fit_minimax_fcomb(1.0));
  EXPECT_NO_THROW(fit_minimax_fcomb(10000.0));
  EXPECT_NO_THROW(minimax_fcomb_from_table(5.0));
  EXPECT_NO_THROW(minimax_fcomb_from_table(10000.0));
}

}  // namespace
}  // namespace fcomb
