// SPIR-V loading checks: magic number, size multiple of 4, missing files.
#include "vk_test_fixture.hpp"

#include <cstddef>
#include <vector>

namespace fcomb::vk::test {

TEST(Spirv, LoadsCompiledShader) {
  const auto words = load_spirv(spirv_path("scale.comp.spv"));
  ASSERT_GE(words.size(), 5u);
  EXPECT_EQ(words[0], kSpirvMagic);
}

TEST(Spirv, RejectsBadInput) {
  std::vector<std::byte> bytes(22, std::byte{0});
  EXPECT_THROW(spirv_from_bytes(bytes), Error);  // 22 % 4 != 0
  bytes.resize(20);
  EXPECT_THROW(spirv_from_bytes(bytes), Error);  // magic 0
  std::vector<uint32_t> swapped = {0x03022307, 0, 0, 0, 0};
  EXPECT_THROW(check_spirv(swapped), Error);
  EXPECT_THROW(check_spirv(std::vector<uint32_t>{kSpirvMagic}), Error);  // shorter than the header
  EXPECT_THROW(load_spirv("/nonexistent/shader.spv"), Error);
}

TEST(Errors, MessageNamesCallAndResult) {
  try {
    check(VK_ERROR_DEVICE_LOST, "vkQueueSubmit");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "vkQueueSubmit failed: VK_ERROR_DEVICE_LOST");
    EXPECT_EQ(e.result(), VK_ERROR_DEVICE_LOST);
  }
  EXPECT_EQ(result_name(static_cast<VkResult>(-12345)), "VkResult(-12345)");
  EXPECT_NO_THROW(check(VK_SUCCESS, "vkNothing"));
}

}  // namespace fcomb::vk::test
