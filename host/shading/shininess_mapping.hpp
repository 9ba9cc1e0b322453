// Where each material's Blinn-Phong exponent n comes from.
//
// Priority: the --shininess CLI value (overrides every material), else extras.fcomb.shininess from the file (must
// be in [1, 10000], else an InputError), else the glTF roughness r mapped through the Beckmann correspondence
//   alpha = r^2 (glTF's perceptual roughness squared),  n = 2 / alpha^2 - 2  (Beckmann alpha^2 = 2 / (n + 2)),
// clamped to [1, 10000] (r = 1 gives n = 0 -> 1; r = 0 gives infinity -> 10000; r = 0.5 gives n = 30).
// 10000 is the top of fcomb's exact-source domain (models/domain.hpp).
#pragma once

#include <optional>
#include <string_view>

#include "scene/scene.hpp"

namespace fcomb::render {

enum class ShininessOrigin { cli, extras, roughness };
std::string_view to_string(ShininessOrigin o);

struct Shininess {
  double n = 1.0;
  ShininessOrigin origin = ShininessOrigin::roughness;
};

// The mapping above for one roughness value (r clamped to [0, 1]).
double shininess_from_roughness(double roughness);

// Throws InputError for an out-of-range extras value or CLI override.
Shininess material_shininess(const Material& material, std::optional<double> cli_override);

}  // namespace fcomb::render
