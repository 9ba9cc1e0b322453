// fcomb render --model cook_torrance / low_abc: the physically based models render the sphere without NaN or
// validation messages, put the highlight where Blinn-Phong puts it, match a CPU shading with the double-precision
// BRDFs (fcomb::cook_torrance, fcomb::low_abc) and carry the specular scale documented in shading_model.hpp.
#include <cmath>
#include <cstdio>

#include "models/cook_torrance.hpp"
#include "models/domain.hpp"
#include "models/low_abc.hpp"
#include "models/roughness_mapping.hpp"
#include "shading/shading_model.hpp"
#include "render_fixture.hpp"

namespace fcomb::render::test {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr uint32_t kSize = 128;

class PbrRenderTest : public RenderTest {
 protected:
  Rendered render_with(const Scene& scene, const std::string& model, bool normalize,
                       VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT, FrameOptions options = {}) {
    options.width = kSize;
    options.height = kSize;
    ShadingOptions shading;
    shading.default_model = *parse_shading_model(model);
    shading.force_model = true;
    shading.normalize = normalize;
    Rendered r{{}, prepare_frame(scene, options), plan_shading(scene, shading)};
    Renderer renderer(*device_, scene, kSize, kSize, samples);
    r.image = renderer.render(r.frame.settings, r.plan).image;
    return r;
  }

  // The analytic unit sphere shaded on the CPU through every pixel centre (as sphere_reference_test.cpp) with the
  // double-precision BRDF and the plan's own scale; `interior` marks N.V > 0.3 (away from the silhouette).
  FloatImage cpu_sphere(const Rendered& r, const Scene& scene, std::vector<bool>& interior) {
    const View& v = r.frame.settings.view;
    const Light& light = r.frame.lights.lights.at(0);
    const glm::dvec3 L = -light.direction;
    const glm::dvec3 E = light.color * light.intensity;
    const glm::dvec3 base(scene.materials.at(0).base_color);
    const double ambient = r.frame.settings.ambient.r;
    const CoefficientSet& set = r.plan.sets.at(0);
    const double s = r.plan.gpu.at(0).base_color[3];
    const bool ct = set.model.brdf == ShadingModel::Brdf::cook_torrance;
    const CookTorranceParams ctp = cook_torrance_from_shininess(set.n, kRenderF0);
    const AbcParams abc = low_abc_from_shininess(set.n, kDefaultAbcC, kRenderF0);
    const glm::dvec3 right = glm::normalize(glm::cross(v.forward, v.up));
    const double t = std::tan(v.yfov / 2.0);
    FloatImage img(kSize, kSize);
    interior.assign(std::size_t{kSize} * kSize, false);
    for (uint32_t y = 0; y < kSize; ++y) {
      for (uint32_t x = 0; x < kSize; ++x) {
        const double sx = ((x + 0.5) / kSize * 2.0 - 1.0) * t;
        const double sy = ((y + 0.5) / kSize * 2.0 - 1.0) * t;
        const glm::dvec3 d = glm::normalize(v.forward + sx * right - sy * v.up);
        float* px = img.at(x, y);
        for (int c = 0; c < 3; ++c) px[c] = r.frame.settings.background[static_cast<std::size_t>(c)];
        const double b = glm::dot(v.eye, d);
        const double disc = b * b - (glm::dot(v.eye, v.eye) - 1.0);
        if (disc < 0.0) continue;
        const glm::dvec3 p = v.eye + (-b - std::sqrt(disc)) * d;
        const glm::dvec3 N = glm::normalize(p);
        const glm::dvec3 V = -d;
        interior[std::size_t{y} * kSize + x] = glm::dot(N, V) > 0.3;
        glm::dvec3 color = ambient * base;
        const double NdotL = glm::dot(N, L);
        if (NdotL > 0.0) {
          const Vec3 n{N.x, N.y, N.z}, l{L.x, L.y, L.z}, w{V.x, V.y, V.z};
          const double f = ct ? cook_torrance(n, l, w, ctp) : low_abc(n, l, w, abc);
          color += E * ((base * NdotL + glm::dvec3(s * f * NdotL)) / kPi);
        }
        for (int c = 0; c < 3; ++c) px[c] = static_cast<float>(color[c]);
      }
    }
    return img;
  }
};

TEST_F(PbrRenderTest, BothModelsAreListedWithTheirIds) {
  const auto ct = parse_shading_model("cook_torrance");
  const auto abc = parse_shading_model("low_abc");
  ASSERT_TRUE(ct && abc);
  EXPECT_EQ(ct->glsl_id, 20);
  EXPECT_EQ(abc->glsl_id, 21);
  EXPECT_TRUE(ct->is_brdf() && abc->is_brdf());
  EXPECT_FALSE(parse_shading_model("blinn_phong")->is_brdf());
  const CoefficientSet c = make_coefficients(*ct, 80.0, CoeffSource::paper_fit, false);  // source ignored
  EXPECT_FLOAT_EQ(c.brdf_params[0], static_cast<float>(beckmann_alpha2_from_shininess(80.0)));
  EXPECT_FLOAT_EQ(c.brdf_params[1], 0.04f);
  EXPECT_NEAR(c.specular_scale, 8.0 * kPi / (82.0 * 0.04), 1e-9);
  EXPECT_NEAR(c.specular_scale_normalized, 4.0 * kPi / 0.04, 1e-9);
  const CoefficientSet a = make_coefficients(*abc, 80.0, CoeffSource::exact, false);
  const AbcParams p = low_abc_from_shininess(80.0);
  EXPECT_FLOAT_EQ(a.brdf_params[0], static_cast<float>(p.a));
  EXPECT_FLOAT_EQ(a.brdf_params[1], static_cast<float>(p.b));
  EXPECT_FLOAT_EQ(a.brdf_params[2], 2.0f);
  EXPECT_FLOAT_EQ(a.brdf_params[3], 0.04f);
  EXPECT_THROW(make_coefficients(*ct, 0.5, CoeffSource::exact, false), DomainError);
}

TEST_F(PbrRenderTest, HighlightWhereBlinnPhongPutsIt) {
  SphereSceneDesc desc = standard_sphere();
  desc.segments = 192;
  desc.rings = 96;
  for (bool black : {false, true}) {
    desc.base_color = black ? std::array<double, 3>{0, 0, 0} : std::array<double, 3>{0.2, 0.3, 0.6};
    const Scene scene = load(desc, black ? "black.gltf" : "blue.gltf");
    for (bool normalize : {false, true}) {
      const Rendered bp = render_with(scene, "blinn_phong", normalize);
      const Peak ref = brightest(bp.image);
      for (const char* model : {"cook_torrance", "low_abc"}) {
        SCOPED_TRACE(std::string(model) + (normalize ? " normalized" : "") + (black ? " specular only" : ""));
        const Rendered r = render_with(scene, model, normalize);
        ASSERT_EQ(r.image.non_finite_count(), 0u);
        ASSERT_EQ(r.plan.pipelines.size(), 1u);
        EXPECT_EQ(r.plan.pipelines[0].name, model);
        const Peak p = brightest(r.image);
        EXPECT_LE(distance(p, ref), 2.0) << "peak (" << p.x << ", " << p.y << "), blinn_phong (" << ref.x << ", "
                                         << ref.y << ")";
        const double ratio = p.value / ref.value;
        std::printf("%s%s%s: peak at (%u, %u) vs blinn_phong (%u, %u), value ratio %.4f\n", model,
                    normalize ? " --normalize" : "", black ? " (specular only)" : "", p.x, p.y, ref.x, ref.y, ratio);
        // The scale matches the mirror configuration; here L and V are 44 degrees apart, so the peak is
        // 1/(N.V) = 1/cos(22 deg) = 1.08 higher for both (F = F0 + 2e-6, G = 1). Normalised, ABC's peak is
        // its own A, below (n + 2)/(2 pi): same energy, heavier tail.
        if (std::string(model) == "cook_torrance" || !normalize) {
          EXPECT_GT(ratio, 0.95);
          EXPECT_LT(ratio, 1.15);
        } else {
          EXPECT_GT(ratio, 0.2);
          EXPECT_LT(ratio, 1.0);
        }
      }
    }
  }
}

TEST_F(PbrRenderTest, MatchesCpuShadingWithTheDoubleBrdf) {
  SphereSceneDesc desc = standard_sphere();
  desc.segments = 192;
  desc.rings = 96;
  const Scene scene = load(desc);
  for (const char* model : {"cook_torrance", "low_abc"}) {
    for (bool normalize : {false, true}) {
      SCOPED_TRACE(std::string(model) + (normalize ? " normalized" : ""));
      const Rendered r = render_with(scene, model, normalize);
      ASSERT_EQ(r.image.non_finite_count(), 0u);
      std::vector<bool> interior;
      const FloatImage ref = cpu_sphere(r, scene, interior);
      EXPECT_LE(distance(brightest(r.image), brightest(ref)), 1.5);
      double max_err = 0.0, sum_err = 0.0, peak = 0.0;
      std::size_t count = 0;
      for (uint32_t y = 0; y < kSize; ++y) {
        for (uint32_t x = 0; x < kSize; ++x) {
          if (!interior[std::size_t{y} * kSize + x]) continue;
          for (int c = 0; c < 3; ++c) {
            const double e = std::abs(double{r.image.at(x, y)[c]} - ref.at(x, y)[c]);
            max_err = std::max(max_err, e);
            peak = std::max(peak, double{ref.at(x, y)[c]});
            sum_err += e;
            ++count;
          }
        }
      }
      ASSERT_GT(count, 3u * 4000u);
      const double mean_err = sum_err / static_cast<double>(count);
      std::printf("%s%s vs CPU: max abs %.3g (peak %.3g), mean abs %.3g\n", model, normalize ? " --normalize" : "",
                  max_err, peak, mean_err);
      // Tessellation (flat triangles, interpolated normals) dominates, as for blinn_phong (8.6e-4 measured
      // there at peak 1/pi + diffuse); relative to the peak the same budget.
      EXPECT_LT(max_err, 2.5e-3 * std::max(1.0, peak));  // measured 5.7e-4 / 8.6e-4 (relative to the peak)
      EXPECT_LT(mean_err, 1e-4 * std::max(1.0, peak));   // measured 2.7e-5 / 1.9e-5
    }
  }
}

TEST_F(PbrRenderTest, NoNaNAtGrazingAnglesOrExtremeShininess) {
  SphereSceneDesc desc = standard_sphere();
  desc.segments = 48;
  desc.rings = 24;
  desc.row_shininess = {1, 5, 1000, 10000};
  const Scene row = load(desc, "row.gltf");
  // Light from behind, grazing the rim the camera sees (N.L and N.V both near 0 there), and head on.
  for (const auto& travel : {glm::dvec3(0.0, 0.0, 1.0), glm::dvec3(0.0, -0.02, 1.0), glm::dvec3(1.0, 0.0, 0.0),
                             glm::dvec3(0.0, 0.0, -1.0)}) {
    FrameOptions fo;
    fo.light.direction = -glm::normalize(travel);  // towards the light
    for (const char* model : {"cook_torrance", "low_abc"}) {
      for (bool normalize : {false, true}) {
        const Rendered r = render_with(row, model, normalize, VK_SAMPLE_COUNT_4_BIT, fo);
        EXPECT_EQ(r.image.non_finite_count(), 0u) << model;
        EXPECT_EQ(r.plan.sets.size(), 4u);
      }
    }
  }
}

}  // namespace
}  // namespace fcomb::render::test
