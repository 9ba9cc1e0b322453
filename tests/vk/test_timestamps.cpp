// Timestamp queries around a dispatch: ordered and non-negative (no timing thresholds).
#include "vk_test_fixture.hpp"

#include <cstdint>
#include <vector>

namespace fcomb::vk::test {
namespace {

void timed_dispatch(const Device& device, const TimestampQueries& queries, bool reset_in_cb) {
  constexpr uint32_t n = 4096;
  Buffer src = Buffer::host_visible(device, n * sizeof(float), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  Buffer dst = Buffer::host_visible(device, n * sizeof(float), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  src.fill(1.0f);
  ShaderModule shader(device, std::filesystem::path(spirv_path("scale.comp.spv")));
  ComputePipelineDesc desc;
  desc.storage_buffers = 2;
  desc.push_constant_size = 4;
  desc.spec.add(0, 64u).add(1, 2.0f);
  ComputePipeline pipeline(device, shader, desc);
  VkDescriptorSet set = pipeline.allocate_set({src, dst});
  device.submit_and_wait([&](VkCommandBuffer cb) {
    if (reset_in_cb) queries.reset(cb);
    barrier::host_to_compute(cb);
    queries.write(cb, 0, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT);
    pipeline.bind(cb, set);
    pipeline.push(cb, n);
    ComputePipeline::dispatch_1d(cb, n, 64);
    queries.write(cb, 1, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);
    barrier::compute_to_host(cb);
  });
}

}  // namespace

TEST_F(VkTest, TimestampsAroundDispatch) {
  TimestampQueries queries(*device, 2);
  timed_dispatch(*device, queries, true);
  const auto ticks = queries.read_ticks();
  ASSERT_EQ(ticks.size(), 2u);
  EXPECT_GE(ticks[1], ticks[0]);
  EXPECT_GE(queries.elapsed_ns(ticks, 0, 1), 0.0);
  const auto ns = queries.read_ns();
  EXPECT_EQ(ns[0], 0.0);
  EXPECT_GE(ns[1], 0.0);
  EXPECT_THROW(queries.reset_host(), Error);  // hostQueryReset not enabled on this device
}

TEST_F(VkTest, TimestampsWithHostReset) {
  if (!supported_features(*instance, device->info()).host_query_reset) {
    GTEST_SKIP() << "hostQueryReset unsupported";
  }
  DeviceFeatures features;
  features.host_query_reset = true;
  make_device(features);
  TimestampQueries queries(*device, 2);
  for (int round = 0; round < 2; ++round) {  // the pool is reusable after a host reset
    queries.reset_host();
    timed_dispatch(*device, queries, false);
    const auto ticks = queries.read_ticks();
    EXPECT_GE(ticks[1], ticks[0]);
  }
}

}  // namespace fcomb::vk::test
