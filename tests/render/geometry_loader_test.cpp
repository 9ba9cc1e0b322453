// Accessors and primitive modes as the glTF 2.0 spec has them: sparse accessors applied over a base or over zeros
// (§3.6.2.3), bad sparse data refused with one line; TRIANGLE_STRIP and TRIANGLE_FAN turned into the triangle
// list the spec defines (§3.7.2.1), with and without indices; POINTS and LINES skipped with a note. The scenes are
// written here, shaped like the Khronos samples SimpleSparseAccessor and TriangleWithoutIndices. No Vulkan here.
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <functional>
#include <optional>

#include <tiny_gltf.h>

#include "scene/gltf_accessor.hpp"
#include "scene/input_error.hpp"
#include "scene/primitive_assembly.hpp"
#include "cli/render_report.hpp"
#include "scene/scene_loader.hpp"
#include "test_scenes.hpp"

namespace fcomb::render::test {
namespace {

using json = nlohmann::json;
constexpr int kFloat = 5126, kUbyte = 5121, kUshort = 5123, kUint = 5125;

// A one-mesh document built piece by piece: every bufferView is 4-byte aligned in the one buffer.
struct DocBuilder {
  GltfDoc g;
  DocBuilder() {
    g.json = {{"asset", {{"version", "2.0"}}},
              {"scene", 0},
              {"scenes", {{{"nodes", {0}}}}},
              {"nodes", {{{"mesh", 0}}}},
              {"meshes", {{{"primitives", json::array()}}}},
              {"accessors", json::array()},
              {"bufferViews", json::array()},
              {"buffers", {{{"byteLength", 0}}}}};
  }
  template <typename T>
  int view(const std::vector<T>& values, json extra = json::object()) {
    const std::size_t offset = g.bin.size();
    g.bin.resize(offset + values.size() * sizeof(T));
    std::memcpy(g.bin.data() + offset, values.data(), values.size() * sizeof(T));
    while (g.bin.size() % 4 != 0) g.bin.push_back(0);
    json v = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", values.size() * sizeof(T)}};
    v.update(extra);
    g.json["bufferViews"].push_back(v);
    g.json["buffers"][0]["byteLength"] = g.bin.size();
    return static_cast<int>(g.json["bufferViews"].size()) - 1;
  }
  int accessor(json a) {
    g.json["accessors"].push_back(std::move(a));
    return static_cast<int>(g.json["accessors"].size()) - 1;
  }
  int positions(const std::vector<float>& xyz) {
    return accessor(
        {{"bufferView", view(xyz)}, {"componentType", kFloat}, {"count", xyz.size() / 3}, {"type", "VEC3"}});
  }
  int indices(const std::vector<uint16_t>& i) {
    return accessor({{"bufferView", view(i)}, {"componentType", kUshort}, {"count", i.size()}, {"type", "SCALAR"}});
  }
  void primitive(int position, std::optional<int> index_accessor = std::nullopt,
                 std::optional<int> mode = std::nullopt) {
    json p = {{"attributes", {{"POSITION", position}}}};
    if (index_accessor) p["indices"] = *index_accessor;
    if (mode) p["mode"] = *mode;
    g.json["meshes"][0]["primitives"].push_back(p);
  }
};

class GeometryLoaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = std::filesystem::temp_directory_path() /
          ("fcomb_geometry_test_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir);
  }
  void TearDown() override {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  Scene load(const GltfDoc& g) {
    write_gltf(dir / "s.gltf", with_position_bounds(g));
    return load_scene(dir / "s.gltf");
  }
  // The schema asks every POSITION accessor for min and max (glTF 2.0, 3.7.2.1); these tests are about the
  // accessor's data, not its bounds, so a box that holds any value is filled in where a test left them out.
  static GltfDoc with_position_bounds(GltfDoc g) {
    for (auto& mesh : g.json["meshes"]) {
      for (auto& p : mesh["primitives"]) {
        if (!p.contains("attributes") || !p["attributes"].contains("POSITION")) continue;
        const auto& index = p["attributes"]["POSITION"];
        if (!index.is_number_integer() || index.get<long long>() < 0 ||
            index.get<std::size_t>() >= g.json["accessors"].size()) {
          continue;
        }
        json& a = g.json["accessors"][index.get<std::size_t>()];
        if (!a.contains("min")) a["min"] = {-1e30, -1e30, -1e30};
        if (!a.contains("max")) a["max"] = {1e30, 1e30, 1e30};
      }
    }
    return g;
  }
  // The one-line error loading `g` gives ("" if it loaded).
  std::string error_of(const GltfDoc& g) {
    try {
      load(g);
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.find('\n'), std::string::npos) << "one line: " << m;
      return m;
    }
    return "";
  }
  std::filesystem::path dir;
};

// The triangles of primitive 0 as position triples, for comparing scenes whose index orders differ.
std::vector<std::array<glm::vec3, 3>> triangles(const Scene& s) {
  const MeshPrimitive& p = s.primitives.at(0);
  std::vector<std::array<glm::vec3, 3>> out;
  for (std::size_t t = 0; t + 2 < p.indices.size(); t += 3) {
    out.push_back({p.positions[p.indices[t]], p.positions[p.indices[t + 1]], p.positions[p.indices[t + 2]]});
  }
  return out;
}

float facing_z(const std::array<glm::vec3, 3>& t) { return glm::cross(t[1] - t[0], t[2] - t[0]).z; }

// ---- sparse accessors ----------------------------------------------------------------------------------------

// SimpleSparseAccessor's shape: a base POSITION accessor, and sparse indices and values that displace some vertices.
TEST_F(GeometryLoaderTest, SparseReplacesTheBaseElementsAtItsIndices) {
  DocBuilder b;
  const std::vector<float> base = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  const int pos = b.positions(base);
  for (const int index_type : {kUbyte, kUshort, kUint}) {
    DocBuilder d = b;
    int iview = 0;
    if (index_type == kUbyte) iview = d.view(std::vector<uint8_t>{1, 3});
    if (index_type == kUshort) iview = d.view(std::vector<uint16_t>{1, 3});
    if (index_type == kUint) iview = d.view(std::vector<uint32_t>{1, 3});
    const int vview = d.view(std::vector<float>{5, 0, 1, 0, 7, 2});
    d.g.json["accessors"][pos]["sparse"] = {{"count", 2},
                                            {"indices", {{"bufferView", iview}, {"componentType", index_type}}},
                                            {"values", {{"bufferView", vview}}}};
    d.primitive(pos, d.indices({0, 1, 2, 0, 2, 3}));
    const Scene s = load(d.g);
    const std::vector<glm::vec3> want = {{0, 0, 0}, {5, 0, 1}, {1, 1, 0}, {0, 7, 2}};
    EXPECT_EQ(s.primitives.at(0).positions, want) << "sparse index type " << index_type;
  }
}

TEST_F(GeometryLoaderTest, SparseWithoutABufferViewStartsFromZeros) {
  DocBuilder d;
  const int iview = d.view(std::vector<uint16_t>{1, 2});
  const int vview = d.view(std::vector<float>{1, 0, 0, 0, 1, 0});
  const int pos = d.accessor({{"componentType", kFloat},
                              {"count", 3},
                              {"type", "VEC3"},
                              {"sparse",
                               {{"count", 2},
                                {"indices", {{"bufferView", iview}, {"componentType", kUshort}}},
                                {"values", {{"bufferView", vview}}}}}});
  d.primitive(pos);
  const Scene s = load(d.g);
  const std::vector<glm::vec3> want = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_EQ(s.primitives.at(0).positions, want);
}

TEST_F(GeometryLoaderTest, AnAccessorWithoutABufferViewIsZeros) {
  DocBuilder d;
  const int pos = d.positions({0, 0, 0, 1, 0, 0, 0, 1, 0});
  const int zeros = d.accessor({{"componentType", kFloat}, {"count", 3}, {"type", "VEC3"}});
  d.primitive(pos);
  d.g.json["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = zeros;
  const Scene s = load(d.g);
  // Zero normals are not unit: regenerated, with a warning (the face points +z).
  EXPECT_TRUE(s.primitives.at(0).generated_normals);
  EXPECT_NEAR(s.primitives.at(0).normals.at(0).z, 1.0f, 1e-6f);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("NORMAL"), std::string::npos);
  d.g.json["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = zeros;
  d.g.json["meshes"][0]["primitives"][0]["attributes"].erase("NORMAL");
  const Scene z = load(d.g);  // all-degenerate: loads; the renderer draws nothing of it
  EXPECT_EQ(z.primitives.at(0).positions, std::vector<glm::vec3>(3, glm::vec3(0.0f)));
  d.g.json["accessors"][zeros]["count"] = kMaxZeroAccessorElements + 3;
  EXPECT_NE(error_of(d.g).find("limit for zero-filled accessors"), std::string::npos);
}

// A valid sparse POSITION over a base, with one piece of the sparse part changed by `mutate`.
GltfDoc sparse_doc(const std::function<void(DocBuilder&, json& sparse)>& mutate) {
  DocBuilder d;
  const int pos = d.positions({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0});
  json sparse = {{"count", 2},
                 {"indices", {{"bufferView", d.view(std::vector<uint16_t>{1, 3})}, {"componentType", kUshort}}},
                 {"values", {{"bufferView", d.view(std::vector<float>{2, 0, 0, 2, 2, 0})}}}};
  mutate(d, sparse);
  d.g.json["accessors"][pos]["sparse"] = sparse;
  d.primitive(pos, d.indices({0, 1, 2, 2, 1, 3}));
  return d.g;
}

TEST_F(GeometryLoaderTest, BadSparseDataIsRefusedWithOneLine) {
  EXPECT_EQ(error_of(sparse_doc([](DocBuilder&, json&) {})), "") << "the unmutated document must load";
  const auto with_indices = [](std::vector<uint16_t> i) {
    return [i](DocBuilder& d, json& s) { s["indices"]["bufferView"] = d.view(i); };
  };
  const std::vector<std::pair<std::function<void(DocBuilder&, json&)>, std::string>> cases = {
      {with_indices({3, 1}), "must strictly increase"},
      {with_indices({1, 1}), "must strictly increase"},
      {with_indices({1, 4}), "is not below the accessor's count 4"},
      {[](DocBuilder&, json& s) { s["count"] = 5; }, "above the accessor's count 4"},
      {[](DocBuilder&, json& s) { s["count"] = 3; }, "sparse indices (offset 0, 3 elements"},  // 4-byte index view
      {[](DocBuilder&, json& s) { s["values"]["byteOffset"] = 4; }, "sparse values (offset 4, 2 elements"},
      {[](DocBuilder&, json& s) { s["indices"]["byteOffset"] = 1 << 20; }, "out of range of bufferView"},
      {[](DocBuilder&, json& s) { s["indices"]["componentType"] = kFloat; }, "componentType is 5126"},
      {[](DocBuilder&, json& s) { s["values"]["bufferView"] = 9; }, "no valid bufferView (9"},
      {[](DocBuilder& d, json& s) {
         s["indices"]["bufferView"] = d.view(std::vector<uint16_t>{1, 3}, {{"byteStride", 4}});
       },
       "defines byteStride or target"},
      {[](DocBuilder& d, json& s) {
         s["values"]["bufferView"] = d.view(std::vector<float>(6, 0.0f), {{"target", 34962}});
       },
       "defines byteStride or target"},
      {[](DocBuilder&, json& s) { s["values"]["byteOffset"] = 4294967296.0; }, "limit is 2^31 - 1"},
  };
  for (const auto& [mutate, message] : cases) {
    const std::string e = error_of(sparse_doc(mutate));
    EXPECT_NE(e.find(message), std::string::npos) << "want '" << message << "', got '" << e << "'";
  }
}

TEST_F(GeometryLoaderTest, SparseIndicesOfAnIndexAccessorApplyToo) {
  DocBuilder d;
  const int pos = d.positions({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0});
  const int idx = d.indices({0, 1, 2, 0, 0, 0});
  d.g.json["accessors"][idx]["sparse"] = {
      {"count", 3},
      {"indices", {{"bufferView", d.view(std::vector<uint8_t>{3, 4, 5})}, {"componentType", kUbyte}}},
      {"values", {{"bufferView", d.view(std::vector<uint16_t>{2, 1, 3})}}}};
  d.primitive(pos, idx);
  EXPECT_EQ(load(d.g).primitives.at(0).indices, (std::vector<uint32_t>{0, 1, 2, 2, 1, 3}));
}

// ---- primitive modes -----------------------------------------------------------------------------------------

// A zigzag strip in the z = 0 plane: 0 (0,0) 1 (0,1) 2 (1,0) 3 (1,1) 4 (2,0) 5 (2,1). Its first triangle
// (0, 1, 2) is clockwise seen from +z, so every triangle the spec's strip makes faces -z.
const std::vector<float> kStrip = {0, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0, 2, 0, 0, 2, 1, 0};

TEST_F(GeometryLoaderTest, TriangleStripWithoutIndicesIsTheSpecsTriangleList) {
  DocBuilder d;
  d.primitive(d.positions(kStrip), std::nullopt, kModeTriangleStrip);
  const Scene s = load(d.g);
  // p_i = {v_i, v_{i+(1+i%2)}, v_{i+(2-i%2)}} (§3.7.2.1).
  EXPECT_EQ(s.primitives.at(0).indices, (std::vector<uint32_t>{0, 1, 2, 1, 3, 2, 2, 3, 4, 3, 5, 4}));
  for (const auto& t : triangles(s)) EXPECT_LT(facing_z(t), 0.0f) << "strip winding flipped";
  // The same triangles written as a list give the same primitive.
  DocBuilder list;
  list.primitive(list.positions(kStrip), list.indices({0, 1, 2, 1, 3, 2, 2, 3, 4, 3, 5, 4}));
  const Scene l = load(list.g);
  EXPECT_EQ(triangles(s), triangles(l));
  EXPECT_EQ(s.primitives.at(0).normals, l.primitives.at(0).normals);
}

TEST_F(GeometryLoaderTest, TriangleStripWithIndicesFollowsTheIndexOrder) {
  // The strip's vertices stored backwards and reached through indices 5..0: the same surface as kStrip.
  std::vector<float> reversed;
  for (int v = 5; v >= 0; --v) reversed.insert(reversed.end(), kStrip.begin() + 3 * v, kStrip.begin() + 3 * v + 3);
  DocBuilder d;
  d.primitive(d.positions(reversed), d.indices({5, 4, 3, 2, 1, 0}), kModeTriangleStrip);
  DocBuilder plain;
  plain.primitive(plain.positions(kStrip), std::nullopt, kModeTriangleStrip);
  EXPECT_EQ(triangles(load(d.g)), triangles(load(plain.g)));
}

TEST_F(GeometryLoaderTest, TriangleFanWithAndWithoutIndices) {
  // Centre (0,0), then a counter-clockwise arc seen from +z: every fan triangle faces +z.
  const std::vector<float> fan = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, -1, 1, 0, -1, 0, 0};
  DocBuilder d;
  d.primitive(d.positions(fan), std::nullopt, kModeTriangleFan);
  const Scene s = load(d.g);
  // p_i = {v_{i+1}, v_{i+2}, v_0} (§3.7.2.1).
  EXPECT_EQ(s.primitives.at(0).indices, (std::vector<uint32_t>{1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5, 0}));
  for (const auto& t : triangles(s)) EXPECT_GT(facing_z(t), 0.0f) << "fan winding flipped";
  DocBuilder indexed;
  indexed.primitive(indexed.positions(fan), indexed.indices({0, 1, 2, 3, 4, 5}), kModeTriangleFan);
  EXPECT_EQ(triangles(load(indexed.g)), triangles(s));
  DocBuilder list;
  list.primitive(list.positions(fan), list.indices({0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5}));
  const Scene l = load(list.g);
  EXPECT_EQ(l.primitives.at(0).normals, s.primitives.at(0).normals);  // same surface, same generated normals
}

TEST_F(GeometryLoaderTest, StripsAndFansNeedThreeVertices) {
  for (const int mode : {kModeTriangleStrip, kModeTriangleFan}) {
    DocBuilder d;
    d.primitive(d.positions({0, 0, 0, 1, 0, 0}), std::nullopt, mode);
    EXPECT_NE(error_of(d.g).find("of 2 vertices has no triangle"), std::string::npos) << mode_name(mode);
  }
}

TEST_F(GeometryLoaderTest, PointsAndLinesAreSkippedWithANote) {
  for (const int mode : {kModePoints, kModeLines, kModeLineLoop, kModeLineStrip}) {
    DocBuilder d;
    const int pos = d.positions({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0});
    d.primitive(pos, d.indices({0, 1, 2}));
    d.primitive(pos, d.indices({0, 1, 2, 3}), mode);
    const Scene s = load(d.g);
    ASSERT_EQ(s.primitives.size(), 1u) << mode_name(mode);
    ASSERT_EQ(s.instances.size(), 1u);
    ASSERT_EQ(s.skipped_primitives.size(), 1u);
    EXPECT_EQ(s.skipped_primitives[0].primitive, 1u);
    EXPECT_EQ(s.skipped_primitives[0].mode, mode_name(mode));
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_NE(s.warnings[0].find(mode_name(mode) + " is not drawn"), std::string::npos) << s.warnings[0];
    const json j = scene_json(s);
    ASSERT_EQ(j.at("skipped_primitives").size(), 1u);
    EXPECT_EQ(j["skipped_primitives"][0].at("mode"), mode_name(mode));
    EXPECT_EQ(j["skipped_primitives"][0].at("mesh"), 0);
    EXPECT_EQ(j["skipped_primitives"][0].at("primitive"), 1);
  }
}

TEST_F(GeometryLoaderTest, SkippedPrimitivesAreStillChecked) {
  DocBuilder d;
  const int pos = d.positions({0, 0, 0, 1, 0, 0, 0, 1, 0});
  d.primitive(pos, d.indices({0, 1, 2}));
  d.primitive(pos, d.indices({0, 7}), kModeLines);
  EXPECT_NE(error_of(d.g).find("past the vertex count"), std::string::npos);
  d.g.json["meshes"][0]["primitives"][1]["indices"] = 0;  // the FLOAT POSITION accessor as indices
  EXPECT_NE(error_of(d.g).find("unsigned SCALAR"), std::string::npos);
  d.g.json["meshes"][0]["primitives"][1]["indices"] = 1;
  d.g.json["meshes"][0]["primitives"][1]["material"] = 3;
  EXPECT_NE(error_of(d.g).find("material 3 does not exist"), std::string::npos);
}

TEST_F(GeometryLoaderTest, ASceneOfOnlyPointsAndLinesIsRefused) {
  DocBuilder d;
  const int pos = d.positions({0, 0, 0, 1, 0, 0, 0, 1, 0});
  d.primitive(pos, std::nullopt, kModePoints);
  d.primitive(pos, std::nullopt, kModeLineStrip);
  const std::string e = error_of(d.g);
  EXPECT_NE(e.find("no triangles to draw (every primitive is skipped: "), std::string::npos) << e;
  EXPECT_NE(e.find("POINTS is not drawn"), std::string::npos) << e;
  EXPECT_NE(e.find("LINE_STRIP is not drawn"), std::string::npos) << e;
}

// "When positions are not specified, client implementations SHOULD skip primitive's rendering" (§3.7.2.1).
TEST_F(GeometryLoaderTest, APrimitiveWithoutPositionIsSkipped) {
  DocBuilder d;
  const int pos = d.positions({0, 0, 0, 1, 0, 0, 0, 1, 0});
  d.primitive(pos);
  d.g.json["meshes"][0]["primitives"].push_back({{"attributes", {{"NORMAL", pos}}}, {"indices", d.indices({0, 1, 2})}});
  const Scene s = load(d.g);
  ASSERT_EQ(s.instances.size(), 1u);
  ASSERT_EQ(s.skipped_primitives.size(), 1u);
  EXPECT_EQ(s.skipped_primitives[0].reason, "no POSITION attribute");
  EXPECT_EQ(scene_json(s)["skipped_primitives"][0].at("reason"), "no POSITION attribute");
  d.g.json["meshes"][0]["primitives"][1]["indices"] = pos;  // its indices are still read: FLOAT is refused
  EXPECT_NE(error_of(d.g).find("must be an unsigned SCALAR"), std::string::npos) << error_of(d.g);
  d.g.json["meshes"][0]["primitives"].erase(0);
  d.g.json["meshes"][0]["primitives"][0].erase("indices");
  EXPECT_NE(error_of(d.g).find("no triangles to draw (every primitive is skipped: no POSITION attribute)"),
            std::string::npos);
}

// ---- the reader the other attributes use (TEXCOORD, COLOR_0, TANGENT) -----------------------------------------

// A model with one buffer holding `bytes`, one view over all of it and one accessor of `type` / `component`.
tinygltf::Model one_accessor(const std::vector<uint8_t>& bytes, int type, int component, std::size_t count,
                             bool normalized) {
  tinygltf::Model m;
  m.buffers.emplace_back().data = bytes;
  tinygltf::BufferView& v = m.bufferViews.emplace_back();
  v.buffer = 0;
  v.byteLength = bytes.size();
  tinygltf::Accessor& a = m.accessors.emplace_back();
  a.bufferView = 0;
  a.type = type;
  a.componentType = component;
  a.count = count;
  a.normalized = normalized;
  return m;
}

TEST(GltfAccessor, NormalizedIntegersMapAsTheSpecsTable) {
  // §3.11: UNSIGNED_BYTE c / 255, BYTE max(c / 127, -1), UNSIGNED_SHORT c / 65535.
  const auto ubyte = one_accessor({0, 255, 51, 102}, TINYGLTF_TYPE_VEC2, kUbyte, 2, true);
  EXPECT_EQ(accessor_floats(read_accessor(ubyte, 0, "t")), (std::vector<float>{0.0f, 1.0f, 0.2f, 0.4f}));
  const auto sbyte = one_accessor({0x80, 0x7f, 0x81, 0}, TINYGLTF_TYPE_SCALAR, TINYGLTF_COMPONENT_TYPE_BYTE, 4, true);
  EXPECT_EQ(accessor_floats(read_accessor(sbyte, 0, "t")), (std::vector<float>{-1.0f, 1.0f, -1.0f, 0.0f}));
  const auto ushort = one_accessor({0xff, 0xff, 0, 0}, TINYGLTF_TYPE_SCALAR, kUshort, 2, true);
  EXPECT_EQ(accessor_floats(read_accessor(ushort, 0, "t")), (std::vector<float>{1.0f, 0.0f}));
  const auto plain = one_accessor({7, 200}, TINYGLTF_TYPE_SCALAR, kUbyte, 2, false);
  EXPECT_EQ(accessor_floats(read_accessor(plain, 0, "t")), (std::vector<float>{7.0f, 200.0f}));
  EXPECT_EQ(accessor_uints(read_accessor(plain, 0, "t"), "t"), (std::vector<uint32_t>{7, 200}));
  const auto floats = one_accessor({0, 0, 128, 63}, TINYGLTF_TYPE_SCALAR, kFloat, 1, false);
  EXPECT_EQ(accessor_floats(read_accessor(floats, 0, "t")), (std::vector<float>{1.0f}));
  EXPECT_THROW(accessor_uints(read_accessor(floats, 0, "t"), "t"), InputError);
}

TEST(GltfAccessor, MatrixColumnsSkipTheirPadding) {
  // A MAT2 of bytes: each 2-byte column starts on a 4-byte boundary (§3.6.2.4), so 8 bytes per element.
  const auto m =
      one_accessor({1, 2, 99, 99, 3, 4, 99, 99, 5, 6, 99, 99, 7, 8, 99, 99}, TINYGLTF_TYPE_MAT2, kUbyte, 2, false);
  EXPECT_EQ(accessor_uints(read_accessor(m, 0, "t"), "t"), (std::vector<uint32_t>{1, 2, 3, 4, 5, 6, 7, 8}));
  auto short_view = m;
  short_view.bufferViews[0].byteLength = 15;  // the second element's padding would run past the view
  EXPECT_THROW(read_accessor(short_view, 0, "t"), InputError);
}

}  // namespace
}  // namespace fcomb::render::test
