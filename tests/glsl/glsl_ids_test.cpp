// The GLSL model ids (FCOMB_MODEL_* in lobe.glsl) are fcomb::Model's order: a renamed or reordered enum on
// either side would silently run the wrong model.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "gpu/lobe_params.hpp"
#include "models/model.hpp"

namespace fcomb {
namespace {

TEST(GlslIds, MatchTheCppModels) {
  std::ifstream in(FCOMB_GLSL_LOBE);
  ASSERT_TRUE(in) << FCOMB_GLSL_LOBE;
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  const std::regex define(R"(#define FCOMB_MODEL_([A-Z0-9_]+) (\d+))");
  int found = 0;
  for (std::sregex_iterator it(s.begin(), s.end(), define), end; it != end; ++it) {
    std::string name = (*it)[1].str();
    for (char& ch : name) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    const int id = std::stoi((*it)[2].str());
    if (name == "f_comb_fit") {
      EXPECT_EQ(id, gpu::kGlslModelFcombFit);
    } else {
      const auto m = parse_model(name);
      ASSERT_TRUE(m.has_value()) << name;
      EXPECT_EQ(id, gpu::glsl_model_id(*m)) << name;
    }
    ++found;
  }
  EXPECT_EQ(found, static_cast<int>(kAllModels.size()) + 1);
}

}  // namespace
}  // namespace fcomb
