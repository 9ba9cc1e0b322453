// Compute dispatch end to end: spec constant, push constant, bounds guard, sentinel coverage, staging.
#include "vk_test_fixture.hpp"

#include <bit>
#include <cstdint>
#include <vector>

namespace fcomb::vk::test {
namespace {

constexpr uint32_t kCount = 10000;  // not a multiple of the workgroup size: exercises the guard
constexpr uint32_t kLocalSize = 64;
constexpr uint32_t kTail = 64;              // extra output words past kCount that must stay untouched
constexpr uint32_t kSentinel = 0x7fc00001;  // a quiet NaN no shader result here can produce

// Values whose products and sums are exact in fp32, so any rounding or fusion gives the same bits.
std::vector<float> inputs() {
  std::vector<float> v(kCount);
  for (uint32_t i = 0; i < kCount; ++i) v[i] = static_cast<float>(i % 1000) * 0.25f - 100.0f;
  return v;
}

float expected(float x, float k, uint32_t i) { return x * k + static_cast<float>(i); }

struct ScaleRun {
  std::vector<uint32_t> out_words;  // kCount + kTail words
};

ScaleRun run_scale(const Device& device, float k, bool map) {
  const auto in = inputs();
  const VkBufferUsageFlags usage =
      VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  Buffer src(device, kCount * sizeof(float), usage, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, 0, map);
  Buffer dst(device, (kCount + kTail) * sizeof(float), usage, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, 0, map);
  src.upload(device, in);
  dst.fill_words(device, kSentinel);

  ShaderModule shader(device, std::filesystem::path(spirv_path("scale.comp.spv")));
  ComputePipelineDesc desc;
  desc.storage_buffers = 2;
  desc.push_constant_size = sizeof(uint32_t);
  desc.spec.add(0, kLocalSize).add(1, k);
  ComputePipeline pipeline(device, shader, desc);
  VkDescriptorSet set = pipeline.allocate_set({src, dst});

  device.submit_and_wait([&](VkCommandBuffer cb) {
    barrier::host_to_compute(cb);
    pipeline.bind(cb, set);
    pipeline.push(cb, kCount);
    ComputePipeline::dispatch_1d(cb, kCount, kLocalSize);
    barrier::compute_to_host(cb);
  });
  return {dst.download<uint32_t>(device)};
}

void expect_scaled(const ScaleRun& run, float k) {
  const auto in = inputs();
  ASSERT_EQ(run.out_words.size(), kCount + kTail);
  uint32_t mismatches = 0;
  for (uint32_t i = 0; i < kCount; ++i) {
    const uint32_t want = std::bit_cast<uint32_t>(expected(in[i], k, i));
    if (run.out_words[i] != want && mismatches++ < 5) {
      ADD_FAILURE() << "out[" << i << "] = " << std::bit_cast<float>(run.out_words[i]) << ", want "
                    << std::bit_cast<float>(want);
    }
  }
  EXPECT_EQ(mismatches, 0u);
}

}  // namespace

TEST_F(VkTest, ScaleShaderIsExact) {
  const float k = 3.0f;
  expect_scaled(run_scale(*device, k, true), k);
}

TEST_F(VkTest, EveryOutputOverwrittenAndTailUntouched) {
  const auto run = run_scale(*device, -1.5f, true);
  uint32_t untouched = 0;
  for (uint32_t i = 0; i < kCount; ++i) untouched += run.out_words[i] == kSentinel ? 1u : 0u;
  EXPECT_EQ(untouched, 0u) << "elements still holding the sentinel";
  for (uint32_t i = kCount; i < kCount + kTail; ++i) {
    EXPECT_EQ(run.out_words[i], kSentinel) << "bounds guard failed at " << i;
  }
}

TEST_F(VkTest, StagingPathMatchesMappedPath) {
  const float k = 0.5f;
  const auto run = run_scale(*device, k, false);  // unmapped: upload/fill/download go through copies
  expect_scaled(run, k);
  for (uint32_t i = kCount; i < kCount + kTail; ++i) EXPECT_EQ(run.out_words[i], kSentinel);
}

TEST_F(VkTest, HostVisibleBufferRoundTrip) {
  Buffer b = Buffer::host_visible(*device, 16 * sizeof(int32_t), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  ASSERT_TRUE(b.host_visible());
  std::vector<int32_t> data(16);
  for (int32_t i = 0; i < 16; ++i) data[static_cast<std::size_t>(i)] = i * i - 7;
  b.write(data);
  EXPECT_EQ(b.read<int32_t>(), data);
  EXPECT_EQ(b.read<int32_t>(2, 4 * sizeof(int32_t)), (std::vector<int32_t>{9, 18}));
  EXPECT_THROW(b.write(data, 4), Error);  // past the end
  b.fill(uint32_t{0xdeadbeef});
  for (uint32_t w : b.read<uint32_t>()) EXPECT_EQ(w, 0xdeadbeefu);
}

TEST_F(VkTest, SpecConstantsRejectDuplicates) {
  SpecConstants spec;
  spec.add(0, 1u).add(1, -2).add(2, 0.5f).add(3, true);
  EXPECT_EQ(spec.size(), 4u);
  EXPECT_EQ(spec.info()->dataSize, 16u);
  EXPECT_THROW(spec.add(1, 3u), Error);
}

TEST_F(VkTest, DescriptorCountMismatchThrows) {
  Buffer a = Buffer::host_visible(*device, 64, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  ShaderModule shader(*device, std::filesystem::path(spirv_path("scale.comp.spv")));
  ComputePipelineDesc desc;
  desc.storage_buffers = 2;
  desc.push_constant_size = 4;
  desc.spec.add(0, kLocalSize);
  ComputePipeline pipeline(*device, shader, desc);
  EXPECT_THROW(pipeline.allocate_set({a}), Error);
}

}  // namespace fcomb::vk::test
