// Extra instance and device extensions on request (the viewer's WSI: VK_KHR_surface + platform, VK_KHR_swapchain):
// enabled when offered, a one-line Error naming the extension otherwise. Presentation itself needs a window and is
// tested by tests/view under Xvfb.
#include "vk_test_fixture.hpp"

#include <string>

namespace fcomb::vk::test {
namespace {

TEST_F(VkTest, EnablesOfferedInstanceAndDeviceExtensions) {
  InstanceOptions io = validated();
  io.extensions = {VK_KHR_SURFACE_EXTENSION_NAME, VK_KHR_SURFACE_EXTENSION_NAME};  // duplicates are harmless
  Instance wsi(io);
  DeviceOptions dopt;
  dopt.selector = test_selector();
  dopt.extensions = {VK_KHR_SWAPCHAIN_EXTENSION_NAME};
  Device d(wsi, dopt);
  EXPECT_NE(vkGetDeviceProcAddr(d.handle(), "vkCreateSwapchainKHR"), nullptr);
  EXPECT_EQ(wsi.message_count(), 0u) << wsi.log().summary();
}

TEST_F(VkTest, MissingExtensionsAreOneLineErrors) {
  InstanceOptions io = validated();
  io.extensions = {"VK_FCOMB_no_such_instance_extension"};
  try {
    Instance bad(io);
    FAIL() << "expected Error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("VK_FCOMB_no_such_instance_extension"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
  DeviceOptions dopt;
  dopt.selector = test_selector();
  dopt.extensions = {"VK_FCOMB_no_such_device_extension"};
  try {
    Device bad(*instance, dopt);
    FAIL() << "expected Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("VK_FCOMB_no_such_device_extension"), std::string::npos) << e.what();
    EXPECT_EQ(e.result(), VK_ERROR_EXTENSION_NOT_PRESENT);
  }
}

}  // namespace
}  // namespace fcomb::vk::test
