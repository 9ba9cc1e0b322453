// A validated lavapipe device for GPU tests outside tests/vk (conformance, bench, renderer): validation and
// synchronization validation on, float16 enabled, and zero validation messages required when the test ends
// (including leak reports at destroy). FCOMB_VK_TEST_DEVICE selects another device. Without a Vulkan driver
// (or without that device) each test is skipped with the reason, not failed or crashed.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <exception>
#include <memory>

#include "fcomb/vk/device.hpp"
#include "fcomb/vk/instance.hpp"

namespace fcomb::test {

class LavapipeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    vk::InstanceOptions io;
    io.validation = true;
    io.synchronization_validation = true;
    vk::DeviceOptions d;
    const char* selector = std::getenv("FCOMB_VK_TEST_DEVICE");  // another device by hand; lavapipe under ctest
    d.selector = selector ? selector : "llvmpipe";
    d.features.shader_float16 = true;
    // Without a driver (or without the device asked for) there is nothing to test: skip with the reason, rather
    // than fail in SetUp and then crash in TearDown on the instance that was never made.
    try {
      instance_ = std::make_unique<vk::Instance>(io);
      device_ = std::make_unique<vk::Device>(*instance_, d);
    } catch (const std::exception& e) {
      device_.reset();
      instance_.reset();
      GTEST_SKIP() << "no Vulkan device for this test (" << d.selector << "): " << e.what();
    }
  }
  void TearDown() override {
    if (!instance_) return;  // skipped in SetUp
    auto log = instance_->shared_log();
    device_.reset();
    instance_.reset();
    EXPECT_EQ(log->count(), 0u) << log->summary();
  }
  std::unique_ptr<vk::Instance> instance_;
  std::unique_ptr<vk::Device> device_;
};

}  // namespace fcomb::test
