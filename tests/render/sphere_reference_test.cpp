// (a) The rendered sphere against a CPU shading of the same pixels: ray-sphere intersection through every pixel
// centre for the same camera and light, the same Lambert + c^n terms with the double-precision reference, compared
// in linear float at 1 sample per pixel. What separates the two is the tessellation (a 192x96 UV sphere: flat
// triangles and interpolated normals instead of the analytic surface) and float32 shading; the tolerances below are
// a few times what was measured on lavapipe (stated beside each).
#include <cmath>

#include "models/model.hpp"
#include "render_fixture.hpp"

namespace fcomb::render::test {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr uint32_t kSize = 128;

struct Reference {
  FloatImage image;
  std::vector<bool> interior;  // analytic hit with N.V > 0.3: away from the silhouette, where the mesh differs
};

Reference cpu_sphere(const PreparedFrame& frame, const Scene& scene, double n) {
  const View& v = frame.settings.view;
  const Light& light = frame.lights.lights.at(0);
  const glm::dvec3 L = -light.direction;  // towards the light
  const glm::dvec3 E = light.color * light.intensity;
  const glm::dvec3 base(scene.materials.at(0).base_color);
  const double ambient = frame.settings.ambient.r;
  const ModelInstance lobe(Model::blinn_phong, n);
  const glm::dvec3 right = glm::normalize(glm::cross(v.forward, v.up));
  const double t = std::tan(v.yfov / 2.0);
  Reference ref{FloatImage(kSize, kSize), std::vector<bool>(std::size_t{kSize} * kSize, false)};
  for (uint32_t y = 0; y < kSize; ++y) {
    for (uint32_t x = 0; x < kSize; ++x) {
      const double sx = ((x + 0.5) / kSize * 2.0 - 1.0) * t;  // aspect 1
      const double sy = ((y + 0.5) / kSize * 2.0 - 1.0) * t;  // row 0 is the top
      const glm::dvec3 d = glm::normalize(v.forward + sx * right - sy * v.up);
      float* px = ref.image.at(x, y);
      for (int c = 0; c < 3; ++c) px[c] = frame.settings.background[static_cast<std::size_t>(c)];
      // |eye + s d|^2 = 1
      const double b = glm::dot(v.eye, d);
      const double disc = b * b - (glm::dot(v.eye, v.eye) - 1.0);
      if (disc < 0.0) continue;
      const double s = -b - std::sqrt(disc);
      const glm::dvec3 p = v.eye + s * d;
      const glm::dvec3 N = glm::normalize(p);
      const glm::dvec3 V = -d;
      ref.interior[std::size_t{y} * kSize + x] = glm::dot(N, V) > 0.3;
      glm::dvec3 color = ambient * base;
      const double NdotL = glm::dot(N, L);
      if (NdotL > 0.0) {
        const double c = glm::dot(N, glm::normalize(L + V));
        color += E * ((base * NdotL + glm::dvec3(lobe(c))) / kPi);
      }
      for (int c = 0; c < 3; ++c) px[c] = static_cast<float>(color[c]);
    }
  }
  return ref;
}

class SphereReferenceTest : public RenderTest {};

TEST_F(SphereReferenceTest, BlinnPhongMatchesCpuShading) {
  SphereSceneDesc desc = standard_sphere();
  desc.segments = 192;
  desc.rings = 96;
  desc.shininess = 80.0;
  const Scene scene = load(desc);
  const Rendered r = render(scene, "blinn_phong", kSize, VK_SAMPLE_COUNT_1_BIT);
  ASSERT_EQ(r.image.non_finite_count(), 0u);
  const Reference ref = cpu_sphere(r.frame, scene, 80.0);

  const Peak gpu = brightest(r.image);
  const Peak cpu = brightest(ref.image);
  // Highlight position: the brightest pixel lands within 1.5 px (measured: same pixel).
  EXPECT_LE(distance(gpu, cpu), 1.5) << "GPU peak (" << gpu.x << ", " << gpu.y << "), CPU (" << cpu.x << ", " << cpu.y
                                     << ")";
  // Peak value within 1/255 of the CPU value (summed over RGB: 3/255).
  EXPECT_NEAR(gpu.value, cpu.value, 3.0 / 255.0);

  double max_err = 0.0;
  double sum_err = 0.0;
  std::size_t count = 0;
  for (uint32_t y = 0; y < kSize; ++y) {
    for (uint32_t x = 0; x < kSize; ++x) {
      if (!ref.interior[std::size_t{y} * kSize + x]) continue;
      for (int c = 0; c < 3; ++c) {
        const double e = std::abs(double{r.image.at(x, y)[c]} - ref.image.at(x, y)[c]);
        max_err = std::max(max_err, e);
        sum_err += e;
        ++count;
      }
    }
  }
  ASSERT_GT(count, 3u * 4000u) << "the sphere should cover a good part of the image";
  const double mean_err = sum_err / static_cast<double>(count);
  RecordProperty("max_abs_error", std::to_string(max_err));
  RecordProperty("mean_abs_error", std::to_string(mean_err));
  std::printf("sphere vs CPU: max abs %.3g, mean abs %.3g over %zu channel values\n", max_err, mean_err, count);
  EXPECT_LT(max_err, 1.0 / 255.0);  // measured 8.6e-4
  EXPECT_LT(mean_err, 2e-4);        // measured 4.3e-5
}

TEST_F(SphereReferenceTest, GeneratedNormalsMatchTheFilesNormals) {
  SphereSceneDesc desc = standard_sphere();
  desc.segments = 64;
  desc.rings = 32;
  const Scene with = load(desc, "with.gltf");
  desc.normals = false;
  const Scene without = load(desc, "without.gltf");
  ASSERT_TRUE(without.primitives[0].generated_normals);
  // Area-weighted normals of a UV sphere are the radial direction up to tessellation error (poles and seam
  // excluded: the seam's duplicated vertices see only one side).
  const auto& p = without.primitives[0];
  double worst = 0.0;
  for (std::size_t i = 0; i < p.positions.size(); ++i) {
    const glm::vec3 radial = glm::normalize(p.positions[i]);
    if (std::abs(radial.y) > 0.99f || std::abs(p.positions[i].x) < 1e-6f) continue;
    worst = std::max(worst, double{glm::length(p.normals[i] - radial)});
  }
  EXPECT_LT(worst, 0.02);
  const Rendered a = render(with, "blinn_phong", 64, VK_SAMPLE_COUNT_1_BIT);
  const Rendered b = render(without, "blinn_phong", 64, VK_SAMPLE_COUNT_1_BIT);
  double max_diff = 0.0;
  for (std::size_t i = 0; i < a.image.rgba.size(); ++i) {
    max_diff = std::max(max_diff, double{std::abs(a.image.rgba[i] - b.image.rgba[i])});
  }
  EXPECT_LT(max_diff, 0.25);  // seam pixels differ; everything else is close
}

}  // namespace
}  // namespace fcomb::render::test
