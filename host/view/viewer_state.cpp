#include "view/viewer_state.hpp"

#include <algorithm>
#include <exception>

#include <fmt/format.h>

#include "models/domain.hpp"
#include "scene/input_error.hpp"
#include "shading/shininess_mapping.hpp"

namespace fcomb::view {

ViewerState::ViewerState(const render::Scene& scene, const render::ShadingOptions& base)
    : scene_(scene),
      models_(render::all_shading_models()),
      base_(base),
      options_(base),
      plan_(render::plan_shading(scene, base)) {}

bool ViewerState::replan(const render::ShadingOptions& next) {
  try {
    plan_ = render::plan_shading(scene_, next);
  } catch (const fcomb::DomainError& e) {
    refusal_ = e.what();
    return false;
  } catch (const render::InputError& e) {
    refusal_ = e.what();
    return false;
  }
  options_ = next;
  refusal_.clear();
  return true;
}

double ViewerState::current_n() const {
  if (options_.shininess) return *options_.shininess;
  return plan_.shininess.empty() ? 80.0 : plan_.shininess.front().n;
}

bool ViewerState::apply(Key key) {
  render::ShadingOptions next = options_;
  const auto count = static_cast<int>(models_.size());
  auto index = static_cast<int>(std::find(models_.begin(), models_.end(), options_.default_model) - models_.begin());
  switch (key) {
    case Key::left:
    case Key::right:
      index = ((index + (key == Key::right ? 1 : -1)) % count + count) % count;
      next.default_model = models_[static_cast<std::size_t>(index)];
      next.force_model = true;
      break;
    case Key::up:
    case Key::down: {
      const double n = key == Key::up ? current_n() * kShininessStep : current_n() / kShininessStep;
      next.shininess = std::clamp(n, fcomb::kMinShininess, fcomb::kMaxShininess);
      if (options_.shininess && *next.shininess == *options_.shininess) return false;
      break;
    }
    case Key::reset:
    case Key::quit: return false;
    default: {
      const int digit = static_cast<int>(key) - static_cast<int>(Key::digit1);
      if (digit >= count) return false;
      next.default_model = models_[static_cast<std::size_t>(digit)];
      next.force_model = true;
      break;
    }
  }
  // --max-error picks models itself; a model key means the user wants that model instead.
  if (key != Key::up && key != Key::down) next.max_error.reset();
  return replan(next);
}

void ViewerState::reset() { replan(base_); }

std::string ViewerState::model_label() const {
  if (options_.force_model && !options_.max_error) return options_.default_model.name;
  std::string out;
  for (const auto& m : plan_.pipelines) out += (out.empty() ? "" : "+") + m.name;
  return out;
}

std::string ViewerState::shininess_label() const {
  if (options_.shininess) return fmt::format("n {:.4g}", *options_.shininess);
  if (plan_.shininess.empty()) return "n -";
  const double n0 = plan_.shininess.front().n;
  const bool same = std::all_of(plan_.shininess.begin(), plan_.shininess.end(),
                                [&](const render::Shininess& s) { return s.n == n0; });
  return same ? fmt::format("n {:.4g} (scene)", n0) : std::string("n per material");
}

}  // namespace fcomb::view
