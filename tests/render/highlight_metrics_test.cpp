// `compare` measures an approximation's error inside a highlight brighter than 1: a white sphere under the default
// light (diffuse + specular reach about 2) rendered with exact Blinn-Phong and F_KV, where the metrics and the
// heatmap values must be those of the linear values, not of values clamped to [0, 1] (what they were before); and
// the PNG side of the same comparison: the default tone map leaves no pixel clipped, `none` clips the highlight.
#include <algorithm>
#include <cmath>

#include "cli/compare.hpp"
#include "shading/shading_model.hpp"
#include "render_fixture.hpp"

namespace fcomb::render::test {
namespace {

class HighlightMetricsTest : public RenderTest {};

TEST_F(HighlightMetricsTest, ErrorAboveOneIsMeasured) {
  SphereSceneDesc desc = standard_sphere();
  desc.segments = 48;
  desc.rings = 24;
  desc.base_color = {1.0, 1.0, 1.0};
  desc.light_travel = std::nullopt;  // the default key light, intensity pi
  const Scene scene = load(desc);
  CompareOptions options;
  options.models = {*parse_shading_model("blinn_phong"), *parse_shading_model("f_kv")};
  options.width = options.height = options.frame.width = options.frame.height = 96;
  options.display = {0.0, ToneMap::none};
  const CompareReport report =
      run_comparison(*device_, VK_SAMPLE_COUNT_4_BIT, scene, plan_comparison(scene, options), options);
  ASSERT_FALSE(report.non_finite.has_value());
  ASSERT_EQ(report.runs.size(), 2u);
  const FloatImage& ref = report.runs[0].image;
  const FloatImage& kv = report.runs[1].image;
  ASSERT_GT(count_pixels_over_1(ref), 0u)
      << "the white sphere's highlight must exceed 1 for this test to mean anything";

  // The measures computed here from the linear values, and from values clamped to [0, 1] (the old definition).
  double linear_sum = 0.0, clamped_sum = 0.0, inside_max = 0.0;
  std::size_t inside_pixel = 0;
  for (std::size_t i = 0; i < ref.rgba.size() / 4; ++i) {
    for (std::size_t k = 0; k < 3; ++k) {
      const double a = kv.rgba[i * 4 + k], b = ref.rgba[i * 4 + k];
      linear_sum += std::abs(a - b);
      clamped_sum += std::abs(std::clamp(a, 0.0, 1.0) - std::clamp(b, 0.0, 1.0));
      // Both above 1: the clamp saw no difference at all here.
      if (a > 1.0 && b > 1.0 && std::abs(a - b) > inside_max) {
        inside_max = std::abs(a - b);
        inside_pixel = i;
      }
    }
  }
  const double values = static_cast<double>(ref.rgba.size() / 4 * 3);
  // F_KV differs from the exact lobe visibly (> 1/255) where both renders are above 1 ...
  ASSERT_GT(inside_max, 1.0 / 255.0);
  // ... and the reported measures are the linear ones, which a clamp would have made smaller.
  const ImageMetrics& m = report.runs[1].metrics;
  EXPECT_NEAR(m.mean_abs, linear_sum / values, 1e-6);
  // The clamped mean is further from it than that tolerance: the old definition fails the check above.
  EXPECT_GT((linear_sum - clamped_sum) / values, 1e-5);
  EXPECT_GE(m.max_abs, inside_max - 1e-6);
  // The heatmap's value at that pixel (max channel |difference|) is the linear difference, not 0.
  const std::vector<float> diff = max_channel_difference(kv, ref);
  EXPECT_GE(diff[inside_pixel], inside_max - 1e-6);

  // The PNGs of the same run: `none` clips the highlight; the default tone map clips nothing.
  EXPECT_GT(report.runs[0].display.clipped, 0u);
  EXPECT_EQ(report.runs[0].display.clipped, count_pixels_over_1(ref));
  const DisplayImage mapped = apply_display_transform(ref, DisplayTransform{});
  EXPECT_EQ(mapped.clipped, 0u);
  EXPECT_EQ(mapped.exposed_over_1, count_pixels_over_1(ref));
  EXPECT_EQ(to_json(report)["models"][0]["clipped_fraction"].get<double>(), report.runs[0].display.clipped_fraction());
  EXPECT_EQ(to_json(report)["display"]["tonemap"], "none");
}

}  // namespace
}  // namespace fcomb::render::test
