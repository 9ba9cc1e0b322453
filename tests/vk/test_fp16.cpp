// fp16 shaders: explicit float16_t arithmetic, and 16-bit storage buffers; skipped where unsupported.
#include "vk_test_fixture.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

namespace fcomb::vk::test {
namespace {

constexpr uint32_t kLocalSize = 64;  // matches local_size_x in the fp16 shaders

// IEEE binary16 <-> float for values the tests use (normal numbers, exact conversions only).
uint16_t to_half(float f) {
  int exponent = 0;
  const float m = std::frexp(f, &exponent);  // f = m * 2^exponent, |m| in [0.5, 1)
  const uint16_t sign = f < 0 ? 0x8000 : 0;
  const auto mantissa = static_cast<uint16_t>(std::lround((std::fabs(m) * 2.0f - 1.0f) * 1024.0f));
  return static_cast<uint16_t>(sign | ((exponent - 1 + 15) << 10) | mantissa);
}

float from_half(uint16_t h) {
  const int exponent = (h >> 10) & 0x1f;
  const float mantissa = static_cast<float>(h & 0x3ff) / 1024.0f;
  const float magnitude = exponent == 0 ? std::ldexp(mantissa, -14) : std::ldexp(1.0f + mantissa, exponent - 15);
  return (h & 0x8000) ? -magnitude : magnitude;
}

void dispatch_two_buffers(const Device& device, const char* spv, const Buffer& src, const Buffer& dst, uint32_t n) {
  ShaderModule shader(device, std::filesystem::path(spirv_path(spv)));
  ComputePipelineDesc desc;
  desc.storage_buffers = 2;
  desc.push_constant_size = sizeof(uint32_t);
  ComputePipeline pipeline(device, shader, desc);
  VkDescriptorSet set = pipeline.allocate_set({src, dst});
  device.submit_and_wait([&](VkCommandBuffer cb) {
    barrier::host_to_compute(cb);
    pipeline.bind(cb, set);
    pipeline.push(cb, n);
    ComputePipeline::dispatch_1d(cb, n, kLocalSize);
    barrier::compute_to_host(cb);
  });
}

}  // namespace

TEST_F(VkTest, Float16Arithmetic) {
  if (!supported_features(*instance, device->info()).shader_float16) {
    GTEST_SKIP() << "shaderFloat16 unsupported on " << device->info().name;
  }
  DeviceFeatures features;
  features.shader_float16 = true;
  make_device(features);
  EXPECT_TRUE(device->enabled_features().shader_float16);

  // Inputs and results exact in fp16 (below 512 the .5 survives), plus 1 + 2^-12, which fp16 cannot hold.
  std::vector<float> in = {0.0f, 1.0f, -2.5f, 0.125f, 100.0f, 256.0f, -0.0625f, 1.0f + 0x1p-12f};
  const auto n = static_cast<uint32_t>(in.size());
  const VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  Buffer src = Buffer::host_visible(*device, n * sizeof(float), usage);
  Buffer dst = Buffer::host_visible(*device, n * sizeof(float), usage);
  src.write(in);
  dst.fill(0x7fc00001u);
  dispatch_two_buffers(*device, "fp16_arith.comp.spv", src, dst, n);

  const auto out = dst.read<float>();
  for (uint32_t i = 0; i + 1 < n; ++i) {
    EXPECT_EQ(out[i], in[i] * 2.0f + 0.5f) << "i=" << i;
  }
  // fp16 rounding of 1 + 2^-12 gives 1 or 1 + 2^-10 depending on mode; fp32 math would give 2.500244.
  const float last = out[n - 1];
  EXPECT_TRUE(last == 2.5f || last == (1.0f + 0x1p-10f) * 2.0f + 0.5f) << "got " << last << ": not computed in fp16";
}

TEST_F(VkTest, Float16StorageBuffers) {
  const DeviceFeatures supported = supported_features(*instance, device->info());
  if (!supported.shader_float16 || !supported.storage_buffer_16bit_access) {
    GTEST_SKIP() << "shaderFloat16 + storageBuffer16BitAccess unsupported on " << device->info().name;
  }
  DeviceFeatures features;
  features.shader_float16 = true;
  features.storage_buffer_16bit_access = true;
  make_device(features);

  std::vector<float> values = {0.5f, -3.0f, 7.25f, 1000.0f, 0.0078125f};
  std::vector<uint16_t> in;
  for (float v : values) in.push_back(to_half(v));
  in.resize(70, to_half(1.0f));  // crosses a workgroup boundary
  const auto n = static_cast<uint32_t>(in.size());
  const VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  // Rounded up to 4 bytes: buffer sizes of odd halves are legal, but keep the tail word clean.
  Buffer src = Buffer::host_visible(*device, (n + 1) / 2 * 4, usage);
  Buffer dst = Buffer::host_visible(*device, (n + 1) / 2 * 4, usage);
  src.fill(uint16_t{0});
  src.write(in);
  dst.fill(uint16_t{0xffff});
  dispatch_two_buffers(*device, "fp16_storage.comp.spv", src, dst, n);

  const auto out = dst.read<uint16_t>(n);
  for (uint32_t i = 0; i < n; ++i) {
    EXPECT_EQ(from_half(out[i]), from_half(in[i]) * 2.0f + 1.0f) << "i=" << i;
  }
}

// lavapipe has every optional feature, so the device path of this check cannot be reached here; the rule itself
// is checked for each feature, and on a device that lacks one the constructor's message is checked too.
TEST(DeviceFeatureCheck, NamesTheFirstMissingFeature) {
  const DeviceFeatures none{};
  const DeviceFeatures all{true, true, true};
  EXPECT_EQ(first_missing_feature(none, none), std::nullopt);
  EXPECT_EQ(first_missing_feature(all, all), std::nullopt);
  EXPECT_EQ(first_missing_feature(none, all), std::nullopt);
  EXPECT_EQ(first_missing_feature(all, none), "shaderFloat16");
  EXPECT_EQ(first_missing_feature({false, true, false}, {true, false, true}), "storageBuffer16BitAccess");
  EXPECT_EQ(first_missing_feature({false, false, true}, {true, true, false}), "hostQueryReset");
  EXPECT_EQ(first_missing_feature({true, false, false}, {false, true, true}), "shaderFloat16");
}

TEST_F(VkTest, MissingFeatureOnThisDeviceIsNamed) {
  const DeviceFeatures supported = supported_features(*instance, device->info());
  DeviceOptions options;
  options.selector = test_selector();
  options.features.shader_float16 = !supported.shader_float16;
  options.features.storage_buffer_16bit_access = !supported.storage_buffer_16bit_access;
  options.features.host_query_reset = !supported.host_query_reset;
  const auto missing = first_missing_feature(options.features, supported);
  if (!missing) {
    // Requesting exactly what is absent requests nothing here: the device must then open.
    EXPECT_NO_THROW(Device(*instance, options));
    return;
  }
  try {
    Device d(*instance, options);
    FAIL() << "expected Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("does not support requested feature " + *missing), std::string::npos)
        << e.what();
  }
}

}  // namespace fcomb::vk::test
