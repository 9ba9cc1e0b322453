// Writes the scenes render_cli_test.sh uses into a folder: sphere.gltf, sphere.glb, spheres.gltf (four shininess
// values), nonormals.gltf, and the malformed ones (bad_json.gltf, lines.gltf, no_position.gltf, index_range.gltf,
// accessor_range.gltf, nan.gltf); textured.gltf (checker base colour, roughness texture, MASK) and the bad-image
// ones (missing_image.gltf, corrupt_image.gltf, huge_image.gltf, whose tex0.png is absent, garbled or claims a
// 20000-pixel side).
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <optional>

#include "test_scenes.hpp"

using namespace fcomb::render::test;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_test_scenes DIR\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);
  SphereSceneDesc small = standard_sphere();
  small.segments = 32;
  small.rings = 16;
  const GltfDoc sphere = sphere_scene(small);
  write_gltf(dir / "sphere.gltf", sphere);
  write_glb(dir / "sphere.glb", sphere);
  SphereSceneDesc row = small;
  row.row_shininess = {5, 36, 80, 256};
  row.camera_distance = 9.0;
  write_gltf(dir / "spheres.gltf", sphere_scene(row));
  SphereSceneDesc bare = small;
  bare.normals = false;
  bare.light_travel.reset();
  bare.camera_distance.reset();
  write_gltf(dir / "nonormals.gltf", sphere_scene(bare));

  std::ofstream(dir / "bad_json.gltf") << "{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [";
  GltfDoc lines = sphere;
  lines.json["meshes"][0]["primitives"][0]["mode"] = 1;
  write_gltf(dir / "lines.gltf", lines);
  GltfDoc nopos = sphere;
  nopos.json["meshes"][0]["primitives"][0]["attributes"].erase("POSITION");
  write_gltf(dir / "no_position.gltf", nopos);
  GltfDoc index_range = sphere;
  const std::size_t index_offset = index_range.json["bufferViews"][2]["byteOffset"].get<std::size_t>();
  const uint32_t huge = 1000000;
  std::memcpy(index_range.bin.data() + index_offset + 4, &huge, 4);
  write_gltf(dir / "index_range.gltf", index_range);
  GltfDoc accessor_range = sphere;
  accessor_range.json["accessors"][0]["count"] = accessor_range.json["accessors"][0]["count"].get<std::size_t>() + 10;
  write_gltf(dir / "accessor_range.gltf", accessor_range);
  GltfDoc nan = sphere;
  const float q = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(nan.bin.data() + 12 * 5, &q, 4);
  write_gltf(dir / "nan.gltf", nan);

  QuadSceneDesc textured;
  TestImage checker = TestImage::solid(2, 2, {255, 0, 0, 255});
  checker.set(1, 0, {0, 255, 0, 255});
  checker.set(0, 1, {0, 0, 255, 0});  // transparent: cut out by MASK
  textured.base_color_texture = QuadTexture{checker};
  textured.metallic_roughness_texture = QuadTexture{TestImage::solid(2, 2, {0, 100, 0, 255})};
  textured.alpha_mode = "MASK";
  textured.roughness = 1.0;
  write_quad_scene(dir / "textured.gltf", quad_scene(textured));
  std::filesystem::create_directories(dir / "bad");
  auto bad_image = [&](const char* name, const std::string& prefix, const std::optional<std::vector<uint8_t>>& bytes) {
    QuadSceneDesc d = textured;
    d.source = ImageSource::external_file;
    d.image_prefix = prefix;
    QuadScene scene = quad_scene(d);
    scene.files.resize(1);  // only the base colour image is damaged; the roughness image is absent too
    if (bytes) {
      scene.files[0].second = *bytes;
    } else {
      scene.files.clear();
    }
    write_quad_scene(dir / "bad" / name, scene);
  };
  bad_image("missing_image.gltf", "missing", std::nullopt);
  std::vector<uint8_t> corrupt = encode_png(checker);
  for (std::size_t i = 33; i < corrupt.size(); ++i) corrupt[i] ^= 0xa5;
  bad_image("corrupt_image.gltf", "corrupt", corrupt);
  bad_image("huge_image.gltf", "huge", png_header_only(20000, 20000));
  return 0;
}
