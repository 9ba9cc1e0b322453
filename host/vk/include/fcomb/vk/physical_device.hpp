// Physical-device listing and the --device selector (name substring, driver name/id, type or "#index").
// Shared by `fcomb devices` and every command that opens a Device.
#pragma once

#include "fcomb/vk/instance.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace fcomb::vk {

struct PhysicalDeviceInfo {
  uint32_t index = 0;  // position in vkEnumeratePhysicalDevices order, as used by "#N"
  VkPhysicalDevice handle = VK_NULL_HANDLE;
  std::string name;
  VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
  uint32_t vendor_id = 0;
  uint32_t device_id = 0;
  uint32_t api_version = 0;  // what the driver reports, not capped by the instance
  uint32_t driver_version = 0;
  // Valid only when has_driver_properties (Vulkan 1.2 or VK_KHR_driver_properties).
  bool has_driver_properties = false;
  VkDriverId driver_id = VkDriverId{};
  std::string driver_name;  // "llvmpipe"
  std::string driver_info;  // "Mesa 22.3.6 (LLVM 15.0.6)"
  VkConformanceVersion conformance{};

  bool conformant() const noexcept;
};

std::vector<PhysicalDeviceInfo> list_devices(const Instance& instance);

// Selector rules, case-insensitive, first match in enumeration order wins:
//   ""          first conformant device (conformanceVersion != 0); first device if none reports one
//   "#N"        device index N
//   otherwise   exact type name ("cpu", "discrete-gpu", ...) or a substring of the device name, the driver
//               name or the driver id name ("MESA_LLVMPIPE", the "VK_DRIVER_ID_" prefix is optional);
//               "lavapipe" is accepted as an alias for Mesa's llvmpipe.
// Throws Error listing the available devices when nothing matches.
PhysicalDeviceInfo select_device(const std::vector<PhysicalDeviceInfo>& devices, std::string_view selector);
PhysicalDeviceInfo select_device(const Instance& instance, std::string_view selector);

const char* device_type_name(VkPhysicalDeviceType type);  // "cpu", "discrete-gpu", ...
std::string driver_id_name(VkDriverId id);                // "MESA_LLVMPIPE"; unknown: "DRIVER_ID_<n>"
std::string describe(const PhysicalDeviceInfo& device);   // one line, for listings and error messages

}  // namespace fcomb::vk
