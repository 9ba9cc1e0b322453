#include "gpu/lobe_block_json.hpp"

#include <bit>
#include <cctype>
#include <cstdint>
#include <string>

#include <fmt/format.h>

#include "gpu/lobe_params.hpp"

namespace fcomb::gpu {
namespace {

std::string model_define(Model m) {
  std::string name(catalogue_entry(m).name);
  for (char& ch : name) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return "FCOMB_MODEL_" + name;
}

nlohmann::json values(const float (&v)[4]) {
  auto out = nlohmann::json::array();
  for (float x : v) out.push_back(static_cast<double>(x));
  return out;
}

nlohmann::json bits(const float (&v)[4]) {
  auto out = nlohmann::json::array();
  for (float x : v) out.push_back(fmt::format("0x{:08x}", std::bit_cast<std::uint32_t>(x)));
  return out;
}

}  // namespace

nlohmann::json lobe_block_json(const ModelInstance& m) {
  const LobeParams p = lobe_params(m);
  nlohmann::json j;
  j["struct"] = "FcombLobe";
  j["layout"] = "three vec4, 48 bytes, the same under std140 and std430";
  j["model_define"] = model_define(m.model());
  j["model_id"] = glsl_model_id(m.model());
  j["members"] = {{"cubic", values(p.cubic)}, {"epicenter", values(p.epicenter)}, {"shape", values(p.shape)}};
  j["float32_bits"] = {{"cubic", bits(p.cubic)}, {"epicenter", bits(p.epicenter)}, {"shape", bits(p.shape)}};
  return j;
}

}  // namespace fcomb::gpu
