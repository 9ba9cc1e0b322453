#include "shading/shininess_mapping.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "models/domain.hpp"
#include "scene/input_error.hpp"

namespace fcomb::render {

std::string_view to_string(ShininessOrigin o) {
  switch (o) {
    case ShininessOrigin::cli: return "cli";
    case ShininessOrigin::extras: return "extras.fcomb.shininess";
    case ShininessOrigin::roughness: return "roughness";
  }
  return "?";
}

double shininess_from_roughness(double roughness) {
  const double r = std::clamp(roughness, 0.0, 1.0);
  const double alpha = r * r;
  const double alpha2 = alpha * alpha;
  const double n = alpha2 > 0.0 ? 2.0 / alpha2 - 2.0 : std::numeric_limits<double>::infinity();
  return std::clamp(n, kMinShininess, kMaxShininess);
}

Shininess material_shininess(const Material& material, std::optional<double> cli_override) {
  const auto in_domain = [](double n) { return std::isfinite(n) && n >= kMinShininess && n <= kMaxShininess; };
  if (cli_override) {
    if (!in_domain(*cli_override)) {
      throw InputError(
          fmt::format("--shininess must be in [{}, {}], not {}", kMinShininess, kMaxShininess, *cli_override));
    }
    return {*cli_override, ShininessOrigin::cli};
  }
  if (material.shininess) {
    if (!in_domain(*material.shininess)) {
      throw InputError(fmt::format("material '{}': extras.fcomb.shininess {} is outside [{}, {}]", material.name,
                                   *material.shininess, kMinShininess, kMaxShininess));
    }
    return {*material.shininess, ShininessOrigin::extras};
  }
  return {shininess_from_roughness(material.roughness), ShininessOrigin::roughness};
}

}  // namespace fcomb::render
