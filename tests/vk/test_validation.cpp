// Proves the message counter works: deliberate, driver-safe validation errors must be counted.
// Both errors are chosen so lavapipe executes the call harmlessly even though it is invalid.
#include "vk_test_fixture.hpp"

#include <cstdlib>
#include <string>

namespace fcomb::vk::test {
namespace {

bool has_message_containing(const MessageLog& log, const std::string& needle) {
  for (const auto& m : log.messages()) {
    if (m.id_name.find(needle) != std::string::npos || m.text.find(needle) != std::string::npos) return true;
  }
  return false;
}

}  // namespace

TEST_F(VkTest, CountsValidationError) {
  expect_clean = false;
  log->print = false;  // expected noise
  ASSERT_EQ(log->count(), 0u) << log->summary();

  // usage = 0 violates VUID-VkBufferCreateInfo-usage-requiredbitmask; lavapipe ignores usage bits.
  VkBufferCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
  info.size = 64;
  info.usage = 0;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VkBuffer buffer = VK_NULL_HANDLE;
  const VkResult r = vkCreateBuffer(device->handle(), &info, nullptr, &buffer);
  if (r == VK_SUCCESS) vkDestroyBuffer(device->handle(), buffer, nullptr);

  EXPECT_GE(log->error_count(), 1u);
  EXPECT_TRUE(has_message_containing(*log, "VUID-VkBufferCreateInfo-usage")) << log->summary();

  log->clear();
  EXPECT_EQ(log->count(), 0u);
}

TEST_F(VkTest, CountsSynchronizationHazard) {
  expect_clean = false;
  log->print = false;
  ASSERT_TRUE(instance->synchronization_validation_enabled());

  // Copy reads a buffer the dispatch just wrote, with no barrier: SYNC-HAZARD-READ_AFTER_WRITE.
  // Lavapipe runs commands in order, so the missing barrier is harmless there.
  constexpr uint32_t n = 256;
  const VkBufferUsageFlags usage =
      VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  Buffer src = Buffer::host_visible(*device, n * 4, usage);
  Buffer dst = Buffer::host_visible(*device, n * 4, usage);
  Buffer copy = Buffer::host_visible(*device, n * 4, usage);
  src.fill(1.0f);
  ShaderModule shader(*device, std::filesystem::path(spirv_path("scale.comp.spv")));
  ComputePipelineDesc desc;
  desc.storage_buffers = 2;
  desc.push_constant_size = 4;
  desc.spec.add(0, 64u);
  ComputePipeline pipeline(*device, shader, desc);
  VkDescriptorSet set = pipeline.allocate_set({src, dst});
  device->submit_and_wait([&](VkCommandBuffer cb) {
    pipeline.bind(cb, set);
    pipeline.push(cb, n);
    ComputePipeline::dispatch_1d(cb, n, 64);
    VkBufferCopy region{0, 0, n * 4};
    vkCmdCopyBuffer(cb, dst.handle(), copy.handle(), 1, &region);  // deliberately unsynchronized
    barrier::transfer_to_host(cb);
  });

  EXPECT_GE(log->error_count(), 1u);
  EXPECT_TRUE(has_message_containing(*log, "SYNC-HAZARD-READ")) << log->summary();
}

}  // namespace fcomb::vk::test

namespace fcomb::vk::test {

// VK_LAYER_PATH replaces the loader's explicit-layer search path, which hides the installed layer.
TEST(InstanceValidation, MissingLayerIsAClearError) {
  // Without a driver no instance can be made at all, so there is no missing layer to report: skip, with why.
  try {
    Instance probe{InstanceOptions{}};
  } catch (const Error& e) {
    GTEST_SKIP() << "no Vulkan driver: " << e.what();
  }
  const char* old = std::getenv("VK_LAYER_PATH");
  const std::string saved = old ? old : "";
  ::setenv("VK_LAYER_PATH", "/nonexistent-fcomb-layer-dir", 1);
  try {
    Instance instance(validated());
    ADD_FAILURE() << "expected Error: validation layer should be hidden";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("VK_LAYER_KHRONOS_validation is not installed"), std::string::npos)
        << e.what();
    EXPECT_EQ(e.result(), VK_ERROR_LAYER_NOT_PRESENT);
  }
  if (old) {
    ::setenv("VK_LAYER_PATH", saved.c_str(), 1);
  } else {
    ::unsetenv("VK_LAYER_PATH");
  }
  EXPECT_NO_THROW(Instance{InstanceOptions{}});  // no validation requested: no layer needed
}

}  // namespace fcomb::vk::test
