#include "remez.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace fcomb {
namespace {

// The basis the solve works in: P(x) = y0 + sum_{k = k0..d} c_k t^k with t = (x - e) / s. Unpinned: t in
// [-1, 1] (k0 = 0, y0 = 0); pinned: t = 0 at the pinned endpoint (k0 = 1, y0 = the pinned value), so the pin
// holds exactly whatever the c_k are. Keeps the solve well conditioned for any [a, b].
struct Basis {
  int k0, d;
  double e, s, y0;
  double t(double x) const { return (x - e) / s; }
  double eval(const std::vector<double>& c, double x) const {  // c[k - k0]
    const double tt = t(x);
    double acc = 0.0;
    for (int k = d; k >= k0; --k) acc = acc * tt + c[k - k0];
    for (int k = 0; k < k0; ++k) acc *= tt;
    return y0 + acc;
  }
  // The same polynomial as monomials in x: expand (x - e)^k / s^k binomially.
  std::vector<double> monomials(const std::vector<double>& c) const {
    std::vector<double> out(d + 1, 0.0);
    out[0] = y0;
    for (int k = k0; k <= d; ++k) {
      double binom = 1.0;  // C(k, j)
      for (int j = 0; j <= k; ++j) {
        out[j] += c[k - k0] * binom * std::pow(-e, k - j) / std::pow(s, k);
        binom = binom * (k - j) / (j + 1);
      }
    }
    return out;
  }
};

// Solves A z = r in place (row-major m x m) by Gaussian elimination with partial pivoting. False if singular
// or not finite.
bool solve(std::vector<double>& A, std::vector<double>& r, int m) {
  for (int col = 0; col < m; ++col) {
    int piv = col;
    for (int i = col + 1; i < m; ++i)
      if (std::abs(A[i * m + col]) > std::abs(A[piv * m + col])) piv = i;
    if (!(std::abs(A[piv * m + col]) > 0.0)) return false;
    if (piv != col) {
      for (int j = 0; j < m; ++j) std::swap(A[col * m + j], A[piv * m + j]);
      std::swap(r[col], r[piv]);
    }
    for (int i = col + 1; i < m; ++i) {
      const double f = A[i * m + col] / A[col * m + col];
      for (int j = col; j < m; ++j) A[i * m + j] -= f * A[col * m + j];
      r[i] -= f * r[col];
    }
  }
  for (int i = m - 1; i >= 0; --i) {
    double acc = r[i];
    for (int j = i + 1; j < m; ++j) acc -= A[i * m + j] * r[j];
    r[i] = acc / A[i * m + i];
    if (!std::isfinite(r[i])) return false;
  }
  return true;
}

// Brent's method (golden section + parabolic steps): a minimiser of g on [lo, hi] to within tol.
double brent_minimise(const std::function<double(double)>& g, double lo, double hi, double tol) {
  constexpr double kGolden = 0.3819660112501051;
  double x = lo + kGolden * (hi - lo), w = x, v = x;
  double fx = g(x), fw = fx, fv = fx;
  double d = 0.0, step = 0.0;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    const double tol1 = tol + 1e-12 * std::abs(x), tol2 = 2.0 * tol1;
    if (std::abs(x - mid) <= tol2 - 0.5 * (hi - lo)) break;
    bool golden = true;
    if (std::abs(step) > tol1) {
      const double r = (x - w) * (fx - fv), q0 = (x - v) * (fx - fw);
      double p = (x - v) * q0 - (x - w) * r, q = 2.0 * (q0 - r);
      if (q > 0.0) p = -p;
      q = std::abs(q);
      if (std::abs(p) < std::abs(0.5 * q * step) && p > q * (lo - x) && p < q * (hi - x)) {
        step = d;
        d = p / q;
        golden = false;
        const double u = x + d;
        if (u - lo < tol2 || hi - u < tol2) d = x < mid ? tol1 : -tol1;
      }
    }
    if (golden) {
      step = (x < mid ? hi : lo) - x;
      d = kGolden * step;
    }
    const double u = std::abs(d) >= tol1 ? x + d : x + (d > 0 ? tol1 : -tol1);
    const double fu = g(u);
    if (fu <= fx) {
      (u < x ? hi : lo) = x;
      v = w, fv = fw, w = x, fw = fx, x = u, fx = fu;
    } else {
      (u < x ? lo : hi) = u;
      if (fu <= fw || w == x) {
        v = w, fv = fw, w = u, fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u, fv = fu;
      }
    }
  }
  return x;
}

struct Extremum {
  double x, e;  // position and signed error f - P
};

// The error's alternating local extrema on [a, b]: dense Chebyshev-spaced samples, one extremum per run of
// constant sign (its largest |e|), refined by Brent's method between the neighbouring samples. The pinned
// endpoint, where the error is fixed, is not a candidate.
std::vector<Extremum> locate_extrema(const std::function<double(double)>& err, double a, double b, int samples,
                                     RemezPin pin) {
  const int first = pin == RemezPin::left ? 1 : 0;
  const int last = pin == RemezPin::right ? samples - 2 : samples - 1;
  std::vector<double> xs(samples), es(samples);
  for (int j = 0; j < samples; ++j) {
    xs[j] = 0.5 * (a + b) - 0.5 * (b - a) * std::cos(std::numbers::pi * j / (samples - 1));
    es[j] = err(xs[j]);
  }
  xs.front() = a, xs.back() = b;
  std::vector<Extremum> out;
  int run_best = -1;
  auto close_run = [&] {
    if (run_best < 0) return;
    const int j = run_best;
    const double s = es[j] > 0 ? 1.0 : -1.0;
    const double lo = xs[std::max(j - 1, first)], hi = xs[std::min(j + 1, last)];
    Extremum best{xs[j], es[j]};
    if (hi > lo) {
      const double x = brent_minimise([&](double t) { return -s * err(t); }, lo, hi, 1e-10 * (b - a));
      const double e = err(x);
      if (s * e > s * best.e) best = {x, e};
    }
    out.push_back(best);
    run_best = -1;
  };
  for (int j = first; j <= last; ++j) {
    if (es[j] == 0.0 || !std::isfinite(es[j])) continue;
    if (run_best >= 0 && (es[j] > 0) != (es[run_best] > 0)) close_run();
    if (run_best < 0 || std::abs(es[j]) > std::abs(es[run_best])) run_best = j;
  }
  close_run();
  return out;
}

// Multiple exchange: from alternating extrema (more than m), drop the smallest while keeping alternation: an end
// alone, or an interior one with the smaller of its neighbours (which then merge into one same-sign run).
void trim_to(std::vector<Extremum>& ex, int m) {
  while (static_cast<int>(ex.size()) > m) {
    const int size = static_cast<int>(ex.size());
    int k = 0;
    for (int i = 1; i < size; ++i)
      if (std::abs(ex[i].e) < std::abs(ex[k].e)) k = i;
    if (k == 0 || k == size - 1 || size - m < 2) {
      ex.erase(ex.begin() + (std::abs(ex.front().e) < std::abs(ex.back().e) ? 0 : size - 1));
    } else {
      const int drop = std::abs(ex[k - 1].e) < std::abs(ex[k + 1].e) ? k - 1 : k + 1;
      ex.erase(ex.begin() + std::max(k, drop));
      ex.erase(ex.begin() + std::min(k, drop));
    }
  }
}

// Single exchange (too few alternations found): put the worst point z into the reference in place of the
// neighbour with the same error sign, shifting at the ends so that signs keep alternating.
void single_exchange(std::vector<double>& ref, const std::vector<double>& ref_err, Extremum z) {
  const int m = static_cast<int>(ref.size());
  auto same = [&](int i) { return (ref_err[i] > 0) == (z.e > 0); };
  if (z.x < ref.front()) {
    if (!same(0)) {
      ref.pop_back();
      ref.insert(ref.begin(), z.x);
    } else {
      ref.front() = z.x;
    }
  } else if (z.x > ref.back()) {
    if (!same(m - 1)) {
      ref.erase(ref.begin());
      ref.push_back(z.x);
    } else {
      ref.back() = z.x;
    }
  } else {
    int k = 0;
    while (k + 1 < m && ref[k + 1] < z.x) ++k;
    if (k + 1 < m) ref[same(k) ? k : k + 1] = z.x;
  }
}

std::vector<double> chebyshev_reference(int m, RemezPin pin) {
  std::vector<double> t(m);
  for (int i = 0; i < m; ++i) {
    const double angle = pin == RemezPin::none   ? std::numbers::pi * i / (m - 1)
                         : pin == RemezPin::left ? std::numbers::pi * (i + 1) / m
                                                 : std::numbers::pi * i / m;
    t[i] = 0.5 - 0.5 * std::cos(angle);
  }
  return t;
}

bool valid_reference(const std::vector<double>& t, int m, RemezPin pin) {
  if (static_cast<int>(t.size()) != m) return false;
  for (int i = 0; i < m; ++i) {
    if (!(t[i] >= 0.0 && t[i] <= 1.0)) return false;
    if (i > 0 && !(t[i] > t[i - 1])) return false;
  }
  return !(pin == RemezPin::left && t.front() == 0.0) && !(pin == RemezPin::right && t.back() == 1.0);
}

}  // namespace

double horner(std::span<const double> c, double x) {
  double acc = 0.0;
  for (auto it = c.rbegin(); it != c.rend(); ++it) acc = acc * x + *it;
  return acc;
}

RemezResult remez(const std::function<double(double)>& f, int degree, double a, double b, const RemezOptions& options) {
  const bool pinned = options.pin != RemezPin::none;
  if (degree < (pinned ? 1 : 0) || degree > 12) throw std::invalid_argument("remez: degree out of range");
  if (!std::isfinite(a) || !std::isfinite(b) || !(a < b)) throw std::invalid_argument("remez: need a < b, finite");

  Basis basis{pinned ? 1 : 0, degree,
              options.pin == RemezPin::none ? 0.5 * (a + b) : (options.pin == RemezPin::left ? a : b),
              options.pin == RemezPin::none ? 0.5 * (b - a) : b - a, pinned ? options.pin_value : 0.0};
  const int nfree = degree + 1 - basis.k0;
  const int m = nfree + 1;  // reference points: free coefficients + the levelled error h
  const int samples = std::max(options.samples_per_point, 4) * m + 1;

  std::vector<double> ref =
      valid_reference(options.reference, m, options.pin) ? options.reference : chebyshev_reference(m, options.pin);
  for (double& t : ref) t = a + t * (b - a);

  RemezResult best;
  best.coefficients.assign(degree + 1, 0.0);
  best.coefficients[0] = basis.y0;
  best.max_error = std::numeric_limits<double>::infinity();
  std::vector<double> c(nfree), A(m * m), r(m);

  for (int it = 1; it <= std::max(options.max_iterations, 1); ++it) {
    // P(x_i) + (-1)^i h = f(x_i): the levelled-error system.
    for (int i = 0; i < m; ++i) {
      const double tt = basis.t(ref[i]);
      double pw = basis.k0 ? tt : 1.0;
      for (int k = 0; k < nfree; ++k, pw *= tt) A[i * m + k] = pw;
      A[i * m + nfree] = (i % 2 == 0) ? 1.0 : -1.0;
      r[i] = f(ref[i]) - basis.y0;
    }
    if (!solve(A, r, m)) break;
    std::copy(r.begin(), r.begin() + nfree, c.begin());
    const double h = r[nfree];

    auto err = [&](double x) { return f(x) - basis.eval(c, x); };
    std::vector<Extremum> ex = locate_extrema(err, a, b, samples, options.pin);
    if (ex.empty()) break;
    const auto worst = *std::max_element(
        ex.begin(), ex.end(), [](const Extremum& p, const Extremum& q) { return std::abs(p.e) < std::abs(q.e); });
    const double max_err = std::abs(worst.e);
    if (!std::isfinite(max_err)) break;
    if (max_err < best.max_error) {
      best.coefficients = basis.monomials(c);
      best.levelled_error = std::abs(h);
      best.max_error = max_err;
      best.reference.resize(m);
      for (int i = 0; i < m; ++i) best.reference[i] = (ref[i] - a) / (b - a);
    }
    best.iterations = it;
    if (max_err - std::abs(h) <= options.tolerance * max_err + 1e-15) {
      // E* lies in [|h|, max_err] (de la Vallee Poussin), so the kept best is within tolerance of it too.
      best.converged = true;
      break;
    }

    std::vector<double> next;
    if (static_cast<int>(ex.size()) >= m) {
      trim_to(ex, m);
      for (const auto& e : ex) next.push_back(e.x);
    } else {
      next = ref;
      std::vector<double> ref_err(m);
      for (int i = 0; i < m; ++i) ref_err[i] = err(ref[i]);
      single_exchange(next, ref_err, worst);
    }
    bool ok = std::is_sorted(next.begin(), next.end()) && std::adjacent_find(next.begin(), next.end()) == next.end();
    if (!ok || next == ref) break;
    ref = std::move(next);
  }
  return best;
}

}  // namespace fcomb
