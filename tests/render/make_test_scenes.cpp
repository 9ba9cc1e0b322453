// Writes the scenes render_cli_test.sh uses into a folder: sphere.gltf, sphere.glb, spheres.gltf (four shininess
// values), nonormals.gltf, and the malformed ones (bad_json.gltf, lines.gltf, no_position.gltf, index_range.gltf,
// accessor_range.gltf, nan.gltf).
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>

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
  return 0;
}
