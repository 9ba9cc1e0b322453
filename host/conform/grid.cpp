#include "conform/grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

namespace fcomb::conform {

Grid make_grid(std::size_t cosine_count, std::size_t shininess_count) {
  constexpr std::size_t kMaxPairs = std::size_t{1} << 26;
  if (cosine_count < 2 || shininess_count < 2) throw std::invalid_argument("conformance grid needs >= 2 cosines and n");
  if (cosine_count > kMaxPairs / shininess_count) {
    throw std::invalid_argument(
        fmt::format("conformance grid of {} x {} is over 2^26 pairs", cosine_count, shininess_count));
  }
  Grid g;
  const std::size_t by_angle = cosine_count / 2, by_t = cosine_count - by_angle;
  for (std::size_t i = 0; i < by_angle; ++i) {
    g.cosines.push_back(static_cast<float>(
        std::cos(0.5 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(by_angle - 1))));
  }
  for (std::size_t i = 0; i < by_t; ++i) {
    const double t = std::pow(10.0, -7.0 + 7.0 * static_cast<double>(i) / static_cast<double>(by_t - 1));
    g.cosines.push_back(static_cast<float>(1.0 - t));
  }
  g.hard_cosines_begin = g.cosines.size();
  const float inf = std::numeric_limits<float>::infinity();
  for (float c : {-1.0f, -0.0f, 0.0f, std::numeric_limits<float>::denorm_min(), std::nextafter(1.0f, 0.0f), 1.0f,
                  std::nextafter(1.0f, 2.0f), 1.001f, std::numeric_limits<float>::quiet_NaN(), inf, -inf}) {
    g.cosines.push_back(c);
  }
  for (std::size_t i = 0; i < shininess_count; ++i) {
    g.shininess.push_back(
        static_cast<float>(std::pow(10.0, 4.0 * static_cast<double>(i) / static_cast<double>(shininess_count - 1))));
  }
  g.hard_shininess_begin = g.shininess.size();
  for (float n :
       {1.0f, std::nextafter(5.0f, 0.0f), 5.0f, 31.999f, 32.0f, 99.999f, 100.0f, 256.0f, 257.0f, 1000.0f, 10000.0f}) {
    g.shininess.push_back(n);
  }
  return g;
}

}  // namespace fcomb::conform

namespace fcomb::conform {
namespace {

struct V3 {
  double x, y, z;
};
double dot3(const V3& a, const V3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

void push_tuple(std::vector<float>& out, double nl, double nv, double nh, double vh) {
  for (double c : {nl, nv, nh, vh}) out.push_back(static_cast<float>(c));
}

// V at polar angle tv (azimuth 0), H at polar angle th and azimuth ph, L = 2 (V.H) H - V: all unit vectors.
void push_reflected(std::vector<float>& out, double tv, double th, double ph) {
  const V3 V{std::sin(tv), 0.0, std::cos(tv)};
  const V3 H{std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)};
  const double vh = dot3(V, H);
  const V3 L{2.0 * vh * H.x - V.x, 2.0 * vh * H.y - V.y, 2.0 * vh * H.z - V.z};
  push_tuple(out, L.z, V.z, H.z, vh);
}

}  // namespace

std::vector<float> brdf_tuples() {
  std::vector<float> out;
  const double kMin = 1e-4;  // fcomb::kMinBrdfCosine (cook_torrance.hpp); FCOMB_MIN_BRDF_COSINE in the GLSL
  std::vector<double> polar;
  for (double deg : {0.0, 10.0, 20.0, 30.0, 45.0, 60.0, 70.0, 80.0, 85.0, 89.0})
    polar.push_back(deg * std::numbers::pi / 180.0);
  for (double nv : {2.0 * kMin, 1e-5}) polar.push_back(std::acos(nv));
  for (double tv : polar) {
    for (double ph : {0.0, 0.5 * std::numbers::pi, 2.0, std::numbers::pi}) {
      push_reflected(out, tv, 0.0, ph);
      for (int i = 0; i < 39; ++i) push_reflected(out, tv, 1e-4 * std::pow(1.5e4, i / 38.0), ph);
    }
  }
  // L = V = N: N.H = 1 exactly, the peak.
  push_tuple(out, 1.0, 1.0, 1.0, 1.0);
  // L = V at other angles: H = L, N.H = N.L, V.H = 1.
  for (double c : {0.9, 0.5, 0.1, 2.0 * kMin, kMin, 1e-5}) push_tuple(out, c, c, c, 1.0);
  // The mirror peak (H = N): N.H = 1, N.L = N.V = V.H, down to grazing.
  for (double c : {1.0, 0.7, 0.2, 1e-2, 2.0 * kMin, kMin, 1e-5, 1e-7}) push_tuple(out, c, c, 1.0, c);
  // N.L at the floor and its float neighbours, and below the horizon (must give 0); V fixed at 30 degrees.
  const float fmin = static_cast<float>(kMin);
  const double s30 = std::sin(std::numbers::pi / 6.0), c30 = std::cos(std::numbers::pi / 6.0);
  for (float nl :
       {std::nextafter(fmin, 0.0f), fmin, std::nextafter(fmin, 1.0f), 0.5f * fmin, 0x1p-20f, 0.0f, -0.0f,
        std::numeric_limits<float>::denorm_min(), -std::numeric_limits<float>::denorm_min(), -1e-4f, -0.3f, -1.0f}) {
    // L in the x-z plane opposite V: L = (-sqrt(1 - nl^2), 0, nl), V = (s30, 0, c30).
    const double l = nl;
    const V3 L{-std::sqrt(std::max(0.0, 1.0 - l * l)), 0.0, l}, V{s30, 0.0, c30};
    const V3 h{L.x + V.x, L.y + V.y, L.z + V.z};
    const double len = std::sqrt(dot3(h, h));
    const V3 H{h.x / len, h.y / len, h.z / len};
    out.push_back(nl);
    for (double c : {V.z, H.z, dot3(V, H)}) out.push_back(static_cast<float>(c));
  }
  // L = -V: no half vector, N.H = V.H = 0 (fcomb::brdf_cosines), one of N.L, N.V <= 0.
  push_tuple(out, c30, -c30, 0.0, 0.0);
  push_tuple(out, -c30, c30, 0.0, 0.0);
  // N.V at and below the floor with the light at 45 degrees (N.H, V.H from the vectors).
  for (double nv : {kMin, 0.5 * kMin, 0.0, -0.01}) {
    const V3 V{std::sqrt(1.0 - nv * nv), 0.0, nv}, L{-std::sqrt(0.5), 0.0, std::sqrt(0.5)};
    const V3 h{L.x + V.x, L.y + V.y, L.z + V.z};
    const double len = std::sqrt(dot3(h, h));
    const V3 H{h.x / len, h.y / len, h.z / len};
    push_tuple(out, L.z, V.z, H.z, dot3(V, H));
  }
  // NaN cosines: N.L NaN gives 0; NaN N.H, N.V or V.H count as 0 (clamps) in a lit tuple.
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int k = 0; k < 4; ++k) {
    float t[4] = {0.5f, 0.5f, 0.9f, 0.8f};
    t[k] = nan;
    out.insert(out.end(), t, t + 4);
  }
  return out;
}

}  // namespace fcomb::conform
