// The raw-JSON bounds the loader applies before any parser walks the text (host/scene/gltf_json_bounds.hpp):
// nesting depth and value count outside strings, escapes honoured, the limits exact. No Vulkan here.
#include <gtest/gtest.h>

#include <string>

#include "scene/gltf_json_bounds.hpp"
#include "scene/input_error.hpp"

namespace fcomb::render::test {
namespace {

TEST(JsonShape, CountsDepthOutsideStrings) {
  EXPECT_EQ(json_shape("").depth, 0);
  EXPECT_EQ(json_shape("1").depth, 0);
  EXPECT_EQ(json_shape("[]").depth, 1);
  EXPECT_EQ(json_shape(R"({"a": [[{}]], "b": []})").depth, 4);
  EXPECT_EQ(json_shape(R"(["[[[{{{", "]]]"])").depth, 1);
  // An escaped quote does not end the string; an escaped backslash before a quote does.
  EXPECT_EQ(json_shape(R"(["\"[[[", [1]])").depth, 2);
  EXPECT_EQ(json_shape(R"(["\\", [[1]]])").depth, 3);
  EXPECT_EQ(json_shape(R"(["\\\"[[", [1]])").depth, 2);
  // Stray closers do not make the depth negative (the parser reports them).
  EXPECT_EQ(json_shape("]]]][[]]").depth, 2);
}

TEST(JsonShape, CountsValues) {
  EXPECT_EQ(json_shape("[]").values, 1u);
  EXPECT_EQ(json_shape("[1, 2, 3]").values, 4u);
  EXPECT_EQ(json_shape("[[1]]").values, 3u);
  EXPECT_EQ(json_shape(R"({"a": 1, "b": [2, 3], "c": {}})").values, 6u);
  EXPECT_EQ(json_shape(R"(["a,b,c", "[1,2]"])").values, 3u);  // commas and brackets inside strings are text
}

TEST(JsonShape, StopsAtTheLimits) {
  const std::string deep(100000, '[');
  EXPECT_EQ(json_shape(deep, 64).depth, 65);
  std::string many = "[0";
  for (int i = 0; i < 1000; ++i) many += ",0";
  many += "]";
  EXPECT_EQ(json_shape(many, 64, 10).values, 11u);
}

TEST(JsonBounds, DepthLimitIsExact) {
  auto nested = [](int depth) { return std::string(static_cast<std::size_t>(depth), '[') + std::string(depth, ']'); };
  EXPECT_NO_THROW(check_json_bounds(nested(kMaxJsonDepth), "at.gltf"));
  try {
    check_json_bounds(nested(kMaxJsonDepth + 1), "over.gltf");
    FAIL() << "depth 65 accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("over.gltf"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("limit of 64"), std::string::npos) << e.what();
  }
  EXPECT_THROW(check_json_size(kMaxJsonBytes + 1, "big.gltf"), InputError);
  EXPECT_NO_THROW(check_json_size(kMaxJsonBytes, "big.gltf"));
}

TEST(JsonBounds, GlbJsonChunk) {
  unsigned char glb[24] = {'g', 'l', 'T', 'F', 2,   0,   0,   0,   24,  0,   0,   0,
                           4,   0,   0,   0,   'J', 'S', 'O', 'N', '[', ']', ' ', ' '};
  EXPECT_EQ(glb_json_chunk(glb, sizeof glb, "g.glb"), "[]  ");
  EXPECT_THROW(glb_json_chunk(glb, 19, "g.glb"), InputError);  // shorter than the header
  glb[12] = 5;                                                 // one byte past the file
  EXPECT_THROW(glb_json_chunk(glb, sizeof glb, "g.glb"), InputError);
  glb[12] = 4;
  glb[16] = 'X';  // not a JSON chunk
  EXPECT_THROW(glb_json_chunk(glb, sizeof glb, "g.glb"), InputError);
}

}  // namespace
}  // namespace fcomb::render::test
