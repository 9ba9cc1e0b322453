// The loader never trusts the file: every malformed input is a one-line InputError naming the problem. Also the
// shininess mapping, node hierarchy transforms, .glb, and the camera choice. No Vulkan here.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <limits>

#include "shading/camera.hpp"
#include "scene/input_error.hpp"
#include "scene/scene_loader.hpp"
#include "shading/shininess_mapping.hpp"
#include "test_scenes.hpp"

namespace fcomb::render::test {
namespace {

class SceneLoaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = std::filesystem::temp_directory_path() /
          ("fcomb_loader_test_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir);
    SphereSceneDesc d = standard_sphere();
    d.segments = 8;
    d.rings = 4;
    doc = sphere_scene(d);
  }
  void TearDown() override {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  // Loads `g` and returns the error message ("" if it loaded).
  std::string error_of(const GltfDoc& g) {
    write_gltf(dir / "s.gltf", g);
    try {
      load_scene(dir / "s.gltf");
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.find('\n'), std::string::npos) << "one line: " << m;
      return m;
    }
    return "";
  }
  std::filesystem::path dir;
  GltfDoc doc;
};

TEST_F(SceneLoaderTest, LoadsTextAndBinaryAlike) {
  write_gltf(dir / "a.gltf", doc);
  write_glb(dir / "b.glb", doc);
  const Scene a = load_scene(dir / "a.gltf");
  const Scene b = load_scene(dir / "b.glb");
  ASSERT_EQ(a.primitives.size(), 1u);
  EXPECT_EQ(a.primitives[0].positions.size(), b.primitives[0].positions.size());
  EXPECT_EQ(a.primitives[0].indices, b.primitives[0].indices);
  EXPECT_EQ(a.lights.size(), 1u);
  ASSERT_TRUE(a.camera.has_value());
  EXPECT_NEAR(a.camera->eye.z, 4.0, 1e-12);
  EXPECT_NEAR(a.camera->forward.z, -1.0, 1e-12);
  EXPECT_EQ(a.materials[0].shininess, 80.0);
  EXPECT_EQ(a.name, "a");
}

TEST_F(SceneLoaderTest, MissingAndMalformedFiles) {
  EXPECT_THROW(load_scene(dir / "missing.gltf"), InputError);
  std::ofstream(dir / "bad.gltf") << "{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [";
  try {
    load_scene(dir / "bad.gltf");
    FAIL() << "malformed JSON loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("malformed glTF"), std::string::npos) << e.what();
  }
}

TEST_F(SceneLoaderTest, ASceneOfOnlyLinesHasNothingToDraw) {
  doc.json["meshes"][0]["primitives"][0]["mode"] = 1;  // more cases: geometry_loader_test.cpp
  EXPECT_NE(error_of(doc).find("no triangles to draw"), std::string::npos);
}

TEST_F(SceneLoaderTest, RejectsMissingPosition) {
  doc.json["meshes"][0]["primitives"][0]["attributes"].erase("POSITION");
  EXPECT_NE(error_of(doc).find("no POSITION"), std::string::npos);
}

TEST_F(SceneLoaderTest, RejectsIndexPastVertexCount) {
  const auto off = doc.json["bufferViews"][2]["byteOffset"].get<std::size_t>();
  const uint32_t huge = 123456;
  std::memcpy(doc.bin.data() + off, &huge, 4);
  EXPECT_NE(error_of(doc).find("past the vertex count"), std::string::npos);
}

TEST_F(SceneLoaderTest, RejectsAccessorsOutOfRange) {
  GltfDoc g = doc;
  g.json["accessors"][0]["count"] = g.json["accessors"][0]["count"].get<std::size_t>() + 1;
  EXPECT_NE(error_of(g).find("out of range"), std::string::npos);
  g = doc;
  g.json["accessors"][0]["byteOffset"] = 4;
  EXPECT_NE(error_of(g).find("out of range"), std::string::npos);
  g = doc;
  g.json["bufferViews"][0]["byteStride"] = 8;  // smaller than a VEC3
  EXPECT_NE(error_of(g).find("byteStride"), std::string::npos);
  g = doc;
  g.json["accessors"][0]["componentType"] = 5123;  // UNSIGNED_SHORT positions
  EXPECT_NE(error_of(g).find("FLOAT VEC3"), std::string::npos);
  g = doc;
  g.json["meshes"][0]["primitives"][0]["indices"] = 99;
  EXPECT_FALSE(error_of(g).empty());
}

TEST_F(SceneLoaderTest, RejectsNonFinitePositionsAndTransforms) {
  GltfDoc g = doc;
  const float inf = std::numeric_limits<float>::infinity();
  std::memcpy(g.bin.data() + 4, &inf, 4);
  EXPECT_NE(error_of(g).find("not finite"), std::string::npos);
  g = doc;
  g.json["nodes"][0]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0};  // 15 numbers
  EXPECT_NE(error_of(g).find("matrix"), std::string::npos);
}

TEST_F(SceneLoaderTest, RejectsNodeCycles) {
  doc.json["nodes"][0]["children"] = {1};
  doc.json["nodes"][1]["children"] = {0};
  EXPECT_FALSE(error_of(doc).empty());
}

TEST_F(SceneLoaderTest, AppliesTheNodeHierarchy) {
  // Parent scales by 2 and moves by +3 in x; the sphere node (child) moves by +1 in y in the parent's frame.
  doc.json["nodes"].push_back(
      {{"name", "parent"}, {"children", {0}}, {"scale", {2.0, 2.0, 2.0}}, {"translation", {3.0, 0.0, 0.0}}});
  doc.json["nodes"][0]["translation"] = {0.0, 1.0, 0.0};
  doc.json["scenes"][0]["nodes"][0] = doc.json["nodes"].size() - 1;
  write_gltf(dir / "h.gltf", doc);
  const Scene s = load_scene(dir / "h.gltf");
  ASSERT_EQ(s.instances.size(), 1u);
  EXPECT_NEAR(s.bounds.center().x, 3.0, 1e-6);
  EXPECT_NEAR(s.bounds.center().y, 2.0, 1e-6);
  EXPECT_NEAR(s.bounds.max.y - s.bounds.min.y, 4.0, 1e-6);
}

TEST_F(SceneLoaderTest, MaterialWithoutNormalsOrMaterialGetsDefaults) {
  doc.json["meshes"][0]["primitives"][0].erase("material");
  doc.json["meshes"][0]["primitives"][0]["attributes"].erase("NORMAL");
  write_gltf(dir / "d.gltf", doc);
  const Scene s = load_scene(dir / "d.gltf");
  EXPECT_TRUE(s.primitives[0].generated_normals);
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[0].name, "default");
  EXPECT_EQ(s.materials[0].roughness, 1.0);
}

TEST(ShininessMapping, RoughnessToExponent) {
  EXPECT_DOUBLE_EQ(shininess_from_roughness(0.5), 30.0);  // alpha = 0.25, 2/0.0625 - 2
  EXPECT_DOUBLE_EQ(shininess_from_roughness(1.0), 1.0);   // n = 0, clamped up
  EXPECT_DOUBLE_EQ(shininess_from_roughness(0.0), 10000.0);
  EXPECT_DOUBLE_EQ(shininess_from_roughness(0.1), 10000.0);  // 19998, clamped
  // Inverse of tools/gltf_writer.py's roughness_from_shininess: r = (2 / (n + 2))^(1/4).
  EXPECT_NEAR(shininess_from_roughness(std::pow(2.0 / 82.0, 0.25)), 80.0, 1e-9);
}

TEST(ShininessMapping, Priority) {
  Material m;
  m.roughness = 0.5;
  EXPECT_EQ(material_shininess(m, std::nullopt).origin, ShininessOrigin::roughness);
  m.shininess = 64.0;
  EXPECT_EQ(material_shininess(m, std::nullopt).n, 64.0);
  EXPECT_EQ(material_shininess(m, 7.0).n, 7.0);
  EXPECT_EQ(material_shininess(m, 7.0).origin, ShininessOrigin::cli);
  m.shininess = 0.5;
  EXPECT_THROW(material_shininess(m, std::nullopt), InputError);
  EXPECT_THROW(material_shininess(m, std::numeric_limits<double>::quiet_NaN()), InputError);
}

TEST(Camera, AutoFramingKeepsTheBoundsInView) {
  Scene s;
  s.bounds.extend(glm::dvec3(-2.0, -1.0, -1.0));
  s.bounds.extend(glm::dvec3(4.0, 3.0, 1.0));
  for (const auto& [w, h] : {std::pair{1024u, 768u}, std::pair{300u, 900u}}) {
    const View v = make_view(s, {}, w, h);
    EXPECT_EQ(v.origin, "auto-framed");
    const glm::dmat4 vp = v.view_projection();
    for (int corner = 0; corner < 8; ++corner) {
      const glm::dvec3 c((corner & 1) ? 4.0 : -2.0, (corner & 2) ? 3.0 : -1.0, (corner & 4) ? 1.0 : -1.0);
      const glm::dvec4 clip = vp * glm::dvec4(c, 1.0);
      const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
      EXPECT_LE(std::abs(ndc.x), 1.0);
      EXPECT_LE(std::abs(ndc.y), 1.0);
      EXPECT_GE(ndc.z, 0.0);
      EXPECT_LE(ndc.z, 1.0);
    }
  }
}

TEST(Camera, OverridesAndErrors) {
  Scene s;
  s.bounds.extend(glm::dvec3(-1.0));
  s.bounds.extend(glm::dvec3(1.0));
  CameraOverrides o;
  o.eye = glm::dvec3(0.0, 0.0, 5.0);
  const View v = make_view(s, o, 64, 64);
  EXPECT_EQ(v.origin, "command line");
  EXPECT_NEAR(v.forward.z, -1.0, 1e-12);
  // The centre projects to the image centre; +Y world is up (negative clip y in Vulkan).
  const glm::dvec4 up = v.view_projection() * glm::dvec4(0.0, 0.5, 0.0, 1.0);
  EXPECT_LT(up.y / up.w, 0.0);
  o.target = o.eye;
  EXPECT_THROW(make_view(s, o, 64, 64), InputError);
  CameraOverrides fov;
  fov.yfov_degrees = 180.0;
  EXPECT_THROW(make_view(s, fov, 64, 64), InputError);
}

}  // namespace
}  // namespace fcomb::render::test
