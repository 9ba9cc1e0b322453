#include "fcomb/vk/physical_device.hpp"

#include "fcomb/vk/error.hpp"
#include "enumerate.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstring>

namespace fcomb::vk {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

bool contains(const std::string& haystack, const std::string& needle) {
  return !needle.empty() && lower(haystack).find(needle) != std::string::npos;
}

std::string available_list(const std::vector<PhysicalDeviceInfo>& devices) {
  std::string out;
  for (const auto& d : devices) {
    out += (out.empty() ? "" : "; ") + describe(d);
  }
  return out;
}

}  // namespace

bool PhysicalDeviceInfo::conformant() const noexcept {
  return has_driver_properties &&
         (conformance.major | conformance.minor | conformance.subminor | conformance.patch) != 0;
}

std::vector<PhysicalDeviceInfo> list_devices(const Instance& instance) {
  std::vector<PhysicalDeviceInfo> out;
  const auto handles = instance.physical_devices();
  for (uint32_t i = 0; i < handles.size(); ++i) {
    PhysicalDeviceInfo info;
    info.index = i;
    info.handle = handles[i];

    VkPhysicalDeviceProperties props{};
    vkGetPhysicalDeviceProperties(handles[i], &props);
    info.name = props.deviceName;
    info.type = props.deviceType;
    info.vendor_id = props.vendorID;
    info.device_id = props.deviceID;
    info.api_version = props.apiVersion;
    info.driver_version = props.driverVersion;

    // The struct is core only where both the instance and the device speak 1.2.
    const bool core12 = std::min(instance.api_version(), props.apiVersion) >= VK_API_VERSION_1_2;
    if (core12 ||
        detail::has_extension(detail::device_extensions(handles[i]), VK_KHR_DRIVER_PROPERTIES_EXTENSION_NAME)) {
      VkPhysicalDeviceDriverProperties driver{};
      driver.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES;
      VkPhysicalDeviceProperties2 props2{};
      props2.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2;
      props2.pNext = &driver;
      vkGetPhysicalDeviceProperties2(handles[i], &props2);
      info.has_driver_properties = true;
      info.driver_id = driver.driverID;
      info.driver_name = driver.driverName;
      info.driver_info = driver.driverInfo;
      info.conformance = driver.conformanceVersion;
    }
    out.push_back(std::move(info));
  }
  return out;
}

PhysicalDeviceInfo select_device(const std::vector<PhysicalDeviceInfo>& devices, std::string_view selector) {
  if (devices.empty()) {
    throw Error("no Vulkan devices found (is a driver installed? check VK_DRIVER_FILES / VK_ICD_FILENAMES)",
                VK_ERROR_INITIALIZATION_FAILED);
  }
  if (selector.empty()) {
    const auto it = std::find_if(devices.begin(), devices.end(), [](const auto& d) { return d.conformant(); });
    return it != devices.end() ? *it : devices.front();
  }
  if (selector.front() == '#') {
    uint32_t index = 0;
    const auto digits = selector.substr(1);
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), index);
    if (ec != std::errc{} || end != digits.data() + digits.size()) {
      throw Error("bad device selector '" + std::string(selector) + "': '#' must be followed by a device index");
    }
    if (index >= devices.size()) {
      throw Error("device selector '" + std::string(selector) +
                  "' is out of range (available: " + available_list(devices) + ")");
    }
    return devices[index];
  }

  std::string needle = lower(selector);
  if (needle == "lavapipe" || needle == "lvp") {
    needle = "llvmpipe";
  }
  if (needle.rfind("vk_driver_id_", 0) == 0) {
    needle = needle.substr(std::strlen("vk_driver_id_"));
  }
  for (const auto& d : devices) {
    if (needle == device_type_name(d.type) || contains(d.name, needle) ||
        (d.has_driver_properties &&
         (contains(d.driver_name, needle) || contains(driver_id_name(d.driver_id), needle)))) {
      return d;
    }
  }
  throw Error("no Vulkan device matches selector '" + std::string(selector) +
              "' (available: " + available_list(devices) + ")");
}

PhysicalDeviceInfo select_device(const Instance& instance, std::string_view selector) {
  return select_device(list_devices(instance), selector);
}

const char* device_type_name(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated-gpu";
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete-gpu";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual-gpu";
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "cpu";
    default: return "other";
  }
}

std::string driver_id_name(VkDriverId id) {
  switch (id) {
#define FCOMB_VK_DRIVER(name) \
  case VK_DRIVER_ID_##name: return #name;
    FCOMB_VK_DRIVER(AMD_PROPRIETARY)
    FCOMB_VK_DRIVER(AMD_OPEN_SOURCE)
    FCOMB_VK_DRIVER(MESA_RADV)
    FCOMB_VK_DRIVER(NVIDIA_PROPRIETARY)
    FCOMB_VK_DRIVER(INTEL_PROPRIETARY_WINDOWS)
    FCOMB_VK_DRIVER(INTEL_OPEN_SOURCE_MESA)
    FCOMB_VK_DRIVER(IMAGINATION_PROPRIETARY)
    FCOMB_VK_DRIVER(QUALCOMM_PROPRIETARY)
    FCOMB_VK_DRIVER(ARM_PROPRIETARY)
    FCOMB_VK_DRIVER(GOOGLE_SWIFTSHADER)
    FCOMB_VK_DRIVER(GGP_PROPRIETARY)
    FCOMB_VK_DRIVER(BROADCOM_PROPRIETARY)
    FCOMB_VK_DRIVER(MESA_LLVMPIPE)
    FCOMB_VK_DRIVER(MOLTENVK)
    FCOMB_VK_DRIVER(COREAVI_PROPRIETARY)
    FCOMB_VK_DRIVER(JUICE_PROPRIETARY)
    FCOMB_VK_DRIVER(VERISILICON_PROPRIETARY)
    FCOMB_VK_DRIVER(MESA_TURNIP)
    FCOMB_VK_DRIVER(MESA_V3DV)
    FCOMB_VK_DRIVER(MESA_PANVK)
    FCOMB_VK_DRIVER(SAMSUNG_PROPRIETARY)
    FCOMB_VK_DRIVER(MESA_VENUS)
    FCOMB_VK_DRIVER(MESA_DOZEN)
    FCOMB_VK_DRIVER(MESA_NVK)
    FCOMB_VK_DRIVER(IMAGINATION_OPEN_SOURCE_MESA)
#undef FCOMB_VK_DRIVER
    default: return "DRIVER_ID_" + std::to_string(static_cast<int>(id));
  }
}

std::string describe(const PhysicalDeviceInfo& d) {
  std::string out = "#" + std::to_string(d.index) + " '" + d.name + "' " + device_type_name(d.type) + ", Vulkan " +
                    version_string(d.api_version);
  if (d.has_driver_properties) {
    out += ", driver " + driver_id_name(d.driver_id) + " (" + d.driver_info + ")";
    if (!d.conformant()) {
      out += ", not conformant";
    }
  }
  return out;
}

}  // namespace fcomb::vk
