// The catalogue's GLSL ids (host/models/catalogue.hpp) against the shaders' #defines, both ways: a row whose id
// or name differs from its FCOMB_MODEL_<NAME> / FCOMB_BENCH_<NAME> #define would silently run the wrong model, and
// a #define without a row would be a model no consumer lists. Every benchmark kernel has its op-count SPIR-V
// (CMake reads the ids from the same #defines), so a new model cannot be left out of the op counts.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <bit>
#include <cstdint>
#include <sstream>

#include <fmt/format.h>

#include "bench/bench_spirv.hpp"
#include "bench/kernels.hpp"
#include "gpu/lobe_block_json.hpp"
#include "gpu/lobe_params.hpp"
#include "models/catalogue.hpp"
#include "models/model.hpp"

namespace fcomb {
namespace {

std::string upper(std::string_view s) {
  std::string out(s);
  for (char& ch : out) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return out;
}

// "MODEL_F_COMB" -> 7, "BENCH_EMPTY" -> 100, ... from every library GLSL file and the benchmark's ids.
std::map<std::string, int> glsl_defines() {
  std::map<std::string, int> out;
  std::vector<std::filesystem::path> files{FCOMB_BENCH_MODELS_GLSL};
  for (const auto& f : std::filesystem::directory_iterator(FCOMB_GLSL_LIBRARY_DIR)) files.push_back(f.path());
  const std::regex define(R"(#define FCOMB_((MODEL|BENCH)_[A-Z0-9_]+) +(\d+))");
  for (const auto& path : files) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    const std::string s = text.str();
    for (std::sregex_iterator it(s.begin(), s.end(), define), end; it != end; ++it) {
      out[(*it)[1].str()] = std::stoi((*it)[3].str());
    }
  }
  return out;
}

TEST(GlslIds, EveryCatalogueRowHasItsDefine) {
  const auto defines = glsl_defines();
  ASSERT_FALSE(defines.empty());
  for (const CatalogueEntry& e : kCatalogue) {
    const auto model = defines.find("MODEL_" + upper(e.name)), bench = defines.find("BENCH_" + upper(e.name));
    const auto it = model != defines.end() ? model : bench;
    ASSERT_NE(it, defines.end()) << e.name << ": no FCOMB_MODEL_" << upper(e.name) << " in the GLSL";
    EXPECT_EQ(it->second, e.glsl_id) << e.name;
  }
}

// `fcomb coeffs --json`'s gpu_block (gpu::lobe_block_json) is the block the shader reads: the members of
// `struct FcombLobe` in lobe.glsl by name and in order, a FCOMB_MODEL_ define the GLSL has with the block's id,
// and the float32 values (and their bits) that lobe_params uploads, for every host-coefficient model.
TEST(GlslIds, GpuBlockJsonIsTheShadersBlock) {
  std::ifstream in(std::filesystem::path(FCOMB_GLSL_LIBRARY_DIR) / "lobe.glsl");
  std::stringstream text;
  text << in.rdbuf();
  const std::string lobe = text.str();
  std::smatch body;
  ASSERT_TRUE(std::regex_search(lobe, body, std::regex(R"(struct FcombLobe \{([^}]*)\};)")));
  std::vector<std::string> members;
  const std::string b = body[1].str();
  const std::regex member(R"(vec4 (\w+);)");
  for (std::sregex_iterator it(b.begin(), b.end(), member), end; it != end; ++it) members.push_back((*it)[1].str());
  ASSERT_EQ(members.size(), 3u);
  const auto defines = glsl_defines();
  int checked = 0;
  for (Model m : kAllModels) {
    if (!has_coefficients(m)) continue;
    for (double n : {1.0, 5.0, 80.0, 1000.0, 10000.0}) {
      const ModelInstance inst(m, n);
      const nlohmann::json j = gpu::lobe_block_json(inst);
      EXPECT_EQ(j.at("struct"), "FcombLobe");
      const std::string define = j.at("model_define");
      ASSERT_TRUE(define.starts_with("FCOMB_"));
      const auto it = defines.find(define.substr(6));
      ASSERT_NE(it, defines.end()) << define;
      EXPECT_EQ(it->second, j.at("model_id").get<int>()) << define;
      const gpu::LobeParams p = gpu::lobe_params(inst);
      const float* uploaded[] = {p.cubic, p.epicenter, p.shape};
      std::vector<std::string> keys;
      for (const auto& [key, value] : j.at("members").items()) keys.push_back(key);
      EXPECT_EQ(keys, members);
      for (std::size_t k = 0; k < members.size(); ++k) {
        for (int i = 0; i < 4; ++i) {
          const float value = static_cast<float>(j.at("members").at(members[k]).at(i).get<double>());
          EXPECT_EQ(std::bit_cast<std::uint32_t>(value), std::bit_cast<std::uint32_t>(uploaded[k][i]))
              << define << " n = " << n << " " << members[k] << "[" << i << "]";
          EXPECT_EQ(j.at("float32_bits").at(members[k]).at(i),
                    fmt::format("0x{:08x}", std::bit_cast<std::uint32_t>(uploaded[k][i])));
        }
      }
      ++checked;
    }
  }
  EXPECT_GE(checked, 20);
}

TEST(GlslIds, EveryModelDefineHasARow) {
  for (const auto& [name, id] : glsl_defines()) {
    if (name.rfind("MODEL_", 0) != 0) continue;
    bool found = false;
    for (const CatalogueEntry& e : kCatalogue) found = found || ("MODEL_" + upper(e.name) == name && e.glsl_id == id);
    EXPECT_TRUE(found) << "FCOMB_" << name << " " << id << " has no catalogue row";
  }
}

TEST(GlslIds, ModelIdsAreTheCatalogues) {
  for (Model m : kAllModels) {
    EXPECT_EQ(gpu::glsl_model_id(m), catalogue_entry(m).glsl_id);
    EXPECT_EQ(parse_model(to_string(m)), m);
  }
  EXPECT_FALSE(parse_model("f_comb_fit").has_value());  // not a Model: its coefficients come from the shader
}

TEST(GlslIds, EveryBenchKernelHasItsDefineAndOpCountKernel) {
  const auto defines = glsl_defines();
  for (const bench::Kernel& k : bench::all_kernels(false)) {
    bool defined = false;
    for (const auto& [name, id] : defines) defined = defined || id == k.model_id;
    EXPECT_TRUE(defined) << k.name << ": id " << k.model_id << " is no #define";
    EXPECT_NO_THROW(gpu::bench_spirv(fmt::format("opcount_{}.spv", k.model_id))) << k.name;
  }
}

}  // namespace
}  // namespace fcomb
