// The catalogue's GLSL ids (host/models/catalogue.hpp) against the shaders' #defines, both ways: a row whose id
// or name differs from its FCOMB_MODEL_<NAME> / FCOMB_BENCH_<NAME> #define would silently run the wrong model, and
// a #define without a row would be a model no consumer lists. Every benchmark kernel has its op-count SPIR-V
// (CMake reads the ids from the same #defines), so a new model cannot be left out of the op counts.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include <fmt/format.h>

#include "bench/bench_spirv.hpp"
#include "bench/kernels.hpp"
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
