// Shared fixture for the fcomb::vk tests: validated instance + device, zero-message check at teardown.
// The check runs after the device and instance are destroyed, so leak reports are counted too.
#pragma once

#include "fcomb/vk/vk.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <exception>
#include <memory>
#include <optional>
#include <string>

namespace fcomb::vk::test {

inline std::string spirv_path(const char* name) { return std::string(FCOMB_VK_TEST_SPIRV_DIR) + "/" + name; }

// FCOMB_VK_TEST_DEVICE overrides the selector (default: first conformant device).
inline std::string test_selector() {
  const char* s = std::getenv("FCOMB_VK_TEST_DEVICE");
  return s ? s : "";
}

inline InstanceOptions validated() {
  InstanceOptions options;
  options.validation = true;
  options.synchronization_validation = true;
  return options;
}

class VkTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // Without a driver there is nothing to test: skip with the reason, rather than fail here and crash in
    // TearDown on the log that was never made.
    try {
      instance.emplace(validated());
      log = instance->shared_log();
      make_device({});
    } catch (const std::exception& e) {
      device.reset();
      instance.reset();
      log.reset();
      GTEST_SKIP() << "no Vulkan device for this test: " << e.what();
    }
  }

  void make_device(const DeviceFeatures& features) {
    device.reset();
    DeviceOptions options;
    options.selector = test_selector();
    options.features = features;
    device.emplace(*instance, options);
  }

  void TearDown() override {
    device.reset();
    instance.reset();
    if (expect_clean && log) {
      EXPECT_EQ(log->count(), 0u) << log->summary();
    }
  }

  std::optional<Instance> instance;
  std::optional<Device> device;
  std::shared_ptr<MessageLog> log;
  bool expect_clean = true;  // the deliberate-error test turns this off
};

}  // namespace fcomb::vk::test
