// libFuzzer target: bytes -> the scene file `fcomb render` reads -> render::load_scene (tinygltf parse, the
// folder jail for external files, the node/mesh/material builder, mesh_validation) -> the GPU-free conversion
// `fcomb render` does next (plan_shading: per-material shininess, model and coefficients; prepare_frame: camera and
// lights for a 64x64 frame). Every input is tried twice:
//   1. as the file itself (a .glb when it starts with "glTF", else .gltf JSON: the loader decides by magic), and
//   2. unless it is already binary, as the JSON chunk of a well-formed .glb whose BIN chunk is a valid 60-byte quad
//      buffer, so JSON-level mutations also reach the binary-buffer code paths.
// The only acceptable failures are render::InputError and fcomb::DomainError (exit 2 in the CLI); any other
// exception, crash, sanitizer report, leak or timeout is a finding.
//
// Built by tools/fuzz.sh (clang-14, -fsanitize=fuzzer,address,undefined) into build-fuzz/.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "models/domain.hpp"
#include "render/frame_setup.hpp"
#include "scene/input_error.hpp"
#include "scene/scene_loader.hpp"
#include "shading/shading_plan.hpp"

namespace {

const std::filesystem::path& work_dir() {
  static const std::filesystem::path dir = [] {
    const char* base = std::getenv("FCOMB_FUZZ_TMP");
    std::filesystem::path d =
        std::filesystem::path(base ? base : "/dev/shm") / ("fcomb-fuzz-" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

void write_file(const std::filesystem::path& p, const uint8_t* data, std::size_t size) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

void put_u32(std::vector<uint8_t>& v, uint32_t x) {
  for (int k = 0; k < 4; ++k) v.push_back(static_cast<uint8_t>(x >> (8 * k)));
}

// A quad: 4 float3 positions (48 bytes) + 6 uint16 indices (12 bytes), what tests/corpus/make_corpus.py uses.
std::vector<uint8_t> quad_bin() {
  const float pos[12] = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
  const uint16_t idx[6] = {0, 1, 2, 0, 2, 3};
  std::vector<uint8_t> b(60);
  std::memcpy(b.data(), pos, 48);
  std::memcpy(b.data() + 48, idx, 12);
  return b;
}

std::vector<uint8_t> wrap_glb(const uint8_t* json, std::size_t size) {
  static const std::vector<uint8_t> bin = quad_bin();
  const std::size_t json_padded = (size + 3) & ~std::size_t{3};
  std::vector<uint8_t> g;
  g.reserve(28 + json_padded + bin.size());
  g.insert(g.end(), {'g', 'l', 'T', 'F'});
  put_u32(g, 2);
  put_u32(g, static_cast<uint32_t>(12 + 8 + json_padded + 8 + bin.size()));
  put_u32(g, static_cast<uint32_t>(json_padded));
  put_u32(g, 0x4E4F534A);  // JSON
  g.insert(g.end(), json, json + size);
  g.resize(20 + json_padded, ' ');
  put_u32(g, static_cast<uint32_t>(bin.size()));
  put_u32(g, 0x004E4942);  // BIN
  g.insert(g.end(), bin.begin(), bin.end());
  return g;
}

void load_and_convert(const std::filesystem::path& p) {
  try {
    const fcomb::render::Scene scene = fcomb::render::load_scene(p);
    fcomb::render::ShadingOptions shading;  // default model, exact coefficients, the file's shininess
    const fcomb::render::ShadingPlan plan = fcomb::render::plan_shading(scene, shading);
    fcomb::render::FrameOptions frame;
    frame.width = 64;
    frame.height = 64;
    const fcomb::render::PreparedFrame prepared = fcomb::render::prepare_frame(scene, frame);
    (void)plan;
    (void)prepared;
  } catch (const fcomb::render::InputError&) {
  } catch (const fcomb::DomainError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  if (size > (1u << 20)) return -1;  // scenes beyond 1 MiB add nothing but time
  const std::filesystem::path p = work_dir() / "scene";
  write_file(p, data, size);
  load_and_convert(p);
  if (size < 4 || std::memcmp(data, "glTF", 4) != 0) {
    const std::vector<uint8_t> glb = wrap_glb(data, size);
    write_file(p, glb.data(), glb.size());
    load_and_convert(p);
  }
  return 0;
}
