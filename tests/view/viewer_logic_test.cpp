// The viewer's key and camera logic without a window: model cycling over every renderer model, n steps of 1.25,
// refusals the coefficient source imposes, reset; the orbit camera starting exactly from `render`'s view.
#include <gtest/gtest.h>

#include "shading/camera.hpp"
#include "shading/shading_model.hpp"
#include "view/orbit_camera.hpp"
#include "view/viewer_state.hpp"

namespace fcomb::view {
namespace {

render::Scene one_material_scene() {
  render::Scene scene;
  scene.materials.push_back(render::Material{});
  scene.bounds.extend({-1.0, -1.0, -1.0});
  scene.bounds.extend({1.0, 2.0, 1.0});
  return scene;
}

render::ShadingOptions options(double n, CoeffSource source = CoeffSource::exact) {
  render::ShadingOptions o;
  o.default_model = *render::parse_shading_model("f_comb");
  o.shininess = n;
  o.source = source;
  return o;
}

TEST(ViewerState, ModelKeysCycleEveryRendererModel) {
  const render::Scene scene = one_material_scene();
  ViewerState s(scene, options(80.0));
  const auto models = render::all_shading_models();
  std::size_t start = 0;
  while (models[start].name != "f_comb") ++start;
  for (std::size_t i = 1; i <= models.size(); ++i) {
    ASSERT_TRUE(s.apply(Key::right));
    EXPECT_EQ(s.model_label(), models[(start + i) % models.size()].name);
    ASSERT_EQ(s.plan().pipelines.size(), 1u);
    EXPECT_EQ(s.plan().pipelines[0].name, s.model_label());
  }
  ASSERT_TRUE(s.apply(Key::left));
  EXPECT_EQ(s.model_label(), models[(start + models.size() - 1) % models.size()].name);
  ASSERT_TRUE(s.apply(Key::digit1));
  EXPECT_EQ(s.model_label(), models[0].name);
  ASSERT_TRUE(s.apply(Key::digit9));
  EXPECT_EQ(s.model_label(), models[8].name);
}

TEST(ViewerState, ShininessStepsAndClamps) {
  const render::Scene scene = one_material_scene();
  ViewerState s(scene, options(80.0));
  EXPECT_EQ(s.shininess_label(), "n 80");
  ASSERT_TRUE(s.apply(Key::up));
  EXPECT_EQ(s.shininess_label(), "n 100");
  EXPECT_DOUBLE_EQ(s.plan().shininess[0].n, 100.0);
  ASSERT_TRUE(s.apply(Key::down));
  ASSERT_TRUE(s.apply(Key::down));
  EXPECT_EQ(s.shininess_label(), "n 64");
  ViewerState low(scene, options(1.0));
  EXPECT_FALSE(low.apply(Key::down));  // already at the domain's floor
  EXPECT_EQ(low.shininess_label(), "n 1");
}

TEST(ViewerState, RefusesWhatTheSourceCannotServeAndResets) {
  const render::Scene scene = one_material_scene();
  ViewerState s(scene, options(256.0, CoeffSource::paper_fit));  // paper_fit covers n in [5, 256]
  EXPECT_FALSE(s.apply(Key::up));
  EXPECT_FALSE(s.refusal().empty());
  EXPECT_EQ(s.shininess_label(), "n 256");
  ASSERT_TRUE(s.apply(Key::down));
  s.apply(Key::right);  // refused too when the next model has no paper_fit source; reset restores either way
  s.reset();
  EXPECT_EQ(s.model_label(), "f_comb");
  EXPECT_EQ(s.shininess_label(), "n 256");
}

TEST(ViewerState, SceneShininessIsLabelled) {
  render::Scene scene = one_material_scene();
  scene.materials[0].shininess = 40.0;
  render::ShadingOptions o = options(80.0);
  o.shininess.reset();
  ViewerState s(scene, o);
  EXPECT_EQ(s.shininess_label(), "n 40 (scene)");
  ASSERT_TRUE(s.apply(Key::up));
  EXPECT_EQ(s.shininess_label(), "n 50");
}

TEST(OrbitCamera, StartsExactlyFromRendersView) {
  const render::Scene scene = one_material_scene();
  OrbitCamera cam(scene, {}, 320, 240);
  EXPECT_FALSE(cam.overrides().eye.has_value());  // untouched: render's own overrides, bit for bit
  const render::View before = render::make_view(scene, {}, 320, 240);
  cam.orbit(0.0, 0.0);
  ASSERT_TRUE(cam.moved());
  const render::View after = render::make_view(scene, cam.overrides(), 320, 240);
  EXPECT_NEAR(glm::length(after.eye - before.eye), 0.0, 1e-9);
  EXPECT_NEAR(glm::length(after.forward - before.forward), 0.0, 1e-9);
  EXPECT_NEAR(after.yfov, before.yfov, 1e-12);
  cam.orbit(100.0, 0.0);  // a horizontal drag keeps the distance and the height
  const render::View turned = render::make_view(scene, cam.overrides(), 320, 240);
  EXPECT_NEAR(glm::length(turned.eye - scene.bounds.center()), glm::length(before.eye - scene.bounds.center()), 1e-9);
  EXPECT_NEAR(turned.eye.y, before.eye.y, 1e-9);
  EXPECT_GT(glm::length(turned.eye - before.eye), 0.1);
  cam.zoom(1.0);
  const render::View closer = render::make_view(scene, cam.overrides(), 320, 240);
  EXPECT_NEAR(glm::length(closer.eye - scene.bounds.center()), 0.9 * glm::length(before.eye - scene.bounds.center()),
              1e-9);
  cam.reset();
  EXPECT_FALSE(cam.overrides().eye.has_value());
}

}  // namespace
}  // namespace fcomb::view
