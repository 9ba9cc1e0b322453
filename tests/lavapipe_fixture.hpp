// A validated lavapipe device for GPU tests outside tests/vk (conformance, bench, renderer): validation and
// synchronization validation on, float16 enabled, and zero validation messages required when the test ends
// (including leak reports at destroy). FCOMB_VK_TEST_DEVICE selects another device.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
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
    instance_ = std::make_unique<vk::Instance>(io);
    vk::DeviceOptions d;
    const char* selector = std::getenv("FCOMB_VK_TEST_DEVICE");  // another device by hand; lavapipe under ctest
    d.selector = selector ? selector : "llvmpipe";
    d.features.shader_float16 = true;
    device_ = std::make_unique<vk::Device>(*instance_, d);
  }
  void TearDown() override {
    auto log = instance_->shared_log();
    device_.reset();
    instance_.reset();
    EXPECT_EQ(log->count(), 0u) << log->summary();
  }
  std::unique_ptr<vk::Instance> instance_;
  std::unique_ptr<vk::Device> device_;
};

}  // namespace fcomb::test
