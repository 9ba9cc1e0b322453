// What the keys change, kept apart from GLFW so it can be tested without a window: the specular model (cycled over
// every model the renderer supports), the shininess override n, and the ShadingPlan that follows from them.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "scene/scene.hpp"
#include "shading/shading_plan.hpp"

namespace fcomb::view {

enum class Key {
  left,
  right,
  up,
  down,
  digit1,
  digit2,
  digit3,
  digit4,
  digit5,
  digit6,
  digit7,
  digit8,
  digit9,
  reset,
  quit
};

inline constexpr double kShininessStep = 1.25;  // Up multiplies n by this, Down divides

class ViewerState {
 public:
  // `base` is the shading the command line asked for (model forced by --model or not, --shininess or not).
  // Throws what plan_shading throws for it.
  ViewerState(const render::Scene& scene, const render::ShadingOptions& base);

  // Applies a model or n key (reset and quit are the caller's). Returns true when the plan changed. A change the
  // coefficient source cannot serve (e.g. n outside paper_fit's [5, 256]) is refused: the state stays as it was
  // and `refusal` says why.
  bool apply(Key key);
  void reset();

  const render::ShadingPlan& plan() const { return plan_; }
  // "f_comb", or the models of a scene whose materials choose their own joined by '+'.
  std::string model_label() const;
  // "n 80", "n 80 (scene)" when the file's value is in use, "n per material" when materials differ.
  std::string shininess_label() const;
  std::optional<double> shininess_override() const { return options_.shininess; }
  const std::string& refusal() const { return refusal_; }

 private:
  bool replan(const render::ShadingOptions& next);
  double current_n() const;

  const render::Scene& scene_;
  std::vector<render::ShadingModel> models_;
  render::ShadingOptions base_;
  render::ShadingOptions options_;
  render::ShadingPlan plan_;
  std::string refusal_;
};

}  // namespace fcomb::view
