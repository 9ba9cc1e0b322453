// Device enumeration and the --device selector rules.
#include "vk_test_fixture.hpp"

#include <string>

namespace fcomb::vk::test {
namespace {

PhysicalDeviceInfo fake(uint32_t index, const char* name, VkPhysicalDeviceType type, bool conformant) {
  PhysicalDeviceInfo d;
  d.index = index;
  d.name = name;
  d.type = type;
  d.api_version = VK_API_VERSION_1_3;
  d.has_driver_properties = true;
  d.driver_id = VK_DRIVER_ID_MESA_RADV;
  d.driver_name = "radv";
  d.conformance = conformant ? VkConformanceVersion{1, 3, 0, 0} : VkConformanceVersion{};
  return d;
}

}  // namespace

TEST_F(VkTest, EnumeratesLavapipe) {
  const auto devices = list_devices(*instance);
  ASSERT_FALSE(devices.empty());
  for (const auto& d : devices) {
    EXPECT_FALSE(d.name.empty());
    EXPECT_GE(d.api_version, VK_API_VERSION_1_1);
    EXPECT_FALSE(describe(d).empty());
  }
  for (const char* selector :
       {"llvmpipe", "LLVMPIPE", "lavapipe", "MESA_LLVMPIPE", "VK_DRIVER_ID_MESA_LLVMPIPE", "cpu"}) {
    const auto d = select_device(devices, selector);
    EXPECT_EQ(d.type, VK_PHYSICAL_DEVICE_TYPE_CPU) << selector;
    ASSERT_TRUE(d.has_driver_properties) << selector;
    EXPECT_EQ(d.driver_id, VK_DRIVER_ID_MESA_LLVMPIPE) << selector;
    EXPECT_EQ(driver_id_name(d.driver_id), "MESA_LLVMPIPE");
  }
  EXPECT_EQ(select_device(devices, "#0").index, 0u);
}

TEST_F(VkTest, BogusSelectorListsDevices) {
  try {
    select_device(*instance, "no-such-gpu-xyz");
    FAIL() << "expected Error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("no-such-gpu-xyz"), std::string::npos) << what;
    EXPECT_NE(what.find("llvmpipe"), std::string::npos) << what;  // the available list
    EXPECT_EQ(what.find('\n'), std::string::npos) << "one-line message: " << what;
  }
  EXPECT_THROW(select_device(*instance, "#99"), Error);
  EXPECT_THROW(select_device(*instance, "#x"), Error);
  DeviceOptions options;
  options.selector = "no-such-gpu-xyz";
  EXPECT_THROW((Device{*instance, options}), Error);
}

TEST_F(VkTest, DefaultPrefersFirstConformantDevice) {
  const std::vector<PhysicalDeviceInfo> devices = {
      fake(0, "Prototype", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, false),
      fake(1, "Shipping", VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU, true),
  };
  EXPECT_EQ(select_device(devices, "").index, 1u);
  EXPECT_EQ(select_device(std::vector{devices[0]}, "").index, 0u);  // none conformant: first
  EXPECT_EQ(select_device(devices, "proto").index, 0u);
  EXPECT_EQ(select_device(devices, "discrete-gpu").index, 0u);
  EXPECT_EQ(select_device(devices, "radv").index, 0u);
  EXPECT_THROW(select_device(std::vector<PhysicalDeviceInfo>{}, ""), Error);
}

TEST_F(VkTest, DeviceExposesQueueAndLimits) {
  EXPECT_TRUE(device->queue_has_graphics());  // lavapipe: one GRAPHICS|COMPUTE|TRANSFER family
  EXPECT_NE(device->queue(), VK_NULL_HANDLE);
  EXPECT_GE(device->api_version(), VK_API_VERSION_1_1);
  EXPECT_GT(device->limits().maxComputeWorkGroupInvocations, 0u);
  EXPECT_GT(device->timestamp_period(), 0.0f);
  EXPECT_GT(device->timestamp_valid_bits(), 0u);
  EXPECT_TRUE(device->find_memory_type(~0u, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT).has_value());
}

}  // namespace fcomb::vk::test
