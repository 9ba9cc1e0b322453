#include "fcomb/vk/device.hpp"

#include "fcomb/vk/error.hpp"
#include "enumerate.hpp"

#include <algorithm>
#include <cstring>
#include <vector>

namespace fcomb::vk {
namespace {

// Which feature structs may be chained, and which extension must be enabled to use them below 1.2.
struct FeatureAvailability {
  bool float16_struct = false;
  const char* float16_extension = nullptr;
  bool host_reset_struct = false;
  const char* host_reset_extension = nullptr;
};

FeatureAvailability availability(uint32_t api_version, const std::vector<VkExtensionProperties>& device_extensions) {
  FeatureAvailability a;
  if (api_version >= VK_API_VERSION_1_2) {
    a.float16_struct = true;
    a.host_reset_struct = true;
    return a;
  }
  if (detail::has_extension(device_extensions, VK_KHR_SHADER_FLOAT16_INT8_EXTENSION_NAME)) {
    a.float16_struct = true;
    a.float16_extension = VK_KHR_SHADER_FLOAT16_INT8_EXTENSION_NAME;
  }
  if (detail::has_extension(device_extensions, VK_EXT_HOST_QUERY_RESET_EXTENSION_NAME)) {
    a.host_reset_struct = true;
    a.host_reset_extension = VK_EXT_HOST_QUERY_RESET_EXTENSION_NAME;
  }
  return a;
}

uint32_t effective_api(const Instance& instance, const PhysicalDeviceInfo& device) {
  return std::min(instance.api_version(), device.api_version);
}

}  // namespace

DeviceFeatures supported_features(const Instance& instance, const PhysicalDeviceInfo& device) {
  const FeatureAvailability a = availability(effective_api(instance, device), detail::device_extensions(device.handle));
  VkPhysicalDevice16BitStorageFeatures storage16{};
  storage16.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_16BIT_STORAGE_FEATURES;
  VkPhysicalDeviceShaderFloat16Int8Features float16{};
  float16.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_FLOAT16_INT8_FEATURES;
  VkPhysicalDeviceHostQueryResetFeatures host_reset{};
  host_reset.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_HOST_QUERY_RESET_FEATURES;

  void* chain = &storage16;  // 16-bit storage is core 1.1, always queryable
  if (a.float16_struct) {
    float16.pNext = chain;
    chain = &float16;
  }
  if (a.host_reset_struct) {
    host_reset.pNext = chain;
    chain = &host_reset;
  }
  VkPhysicalDeviceFeatures2 features2{};
  features2.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2;
  features2.pNext = chain;
  vkGetPhysicalDeviceFeatures2(device.handle, &features2);

  DeviceFeatures out;
  out.shader_float16 = a.float16_struct && float16.shaderFloat16 == VK_TRUE;
  out.storage_buffer_16bit_access = storage16.storageBuffer16BitAccess == VK_TRUE;
  out.host_query_reset = a.host_reset_struct && host_reset.hostQueryReset == VK_TRUE;
  return out;
}

std::optional<std::string> first_missing_feature(const DeviceFeatures& requested, const DeviceFeatures& supported) {
  if (requested.shader_float16 && !supported.shader_float16) return "shaderFloat16";
  if (requested.storage_buffer_16bit_access && !supported.storage_buffer_16bit_access) {
    return "storageBuffer16BitAccess";
  }
  if (requested.host_query_reset && !supported.host_query_reset) return "hostQueryReset";
  return std::nullopt;
}

Device::Device(const Instance& instance, const DeviceOptions& options)
    : info_(select_device(instance, options.selector)), features_(options.features) {
  vkGetPhysicalDeviceProperties(info_.handle, &properties_);
  vkGetPhysicalDeviceMemoryProperties(info_.handle, &memory_);
  api_version_ = effective_api(instance, info_);
  if (api_version_ < VK_API_VERSION_1_1) {
    throw Error(
        "device '" + info_.name + "' supports only Vulkan " + version_string(info_.api_version) + ", fcomb needs 1.1",
        VK_ERROR_INCOMPATIBLE_DRIVER);
  }

  uint32_t family_count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(info_.handle, &family_count, nullptr);
  std::vector<VkQueueFamilyProperties> families(family_count);
  vkGetPhysicalDeviceQueueFamilyProperties(info_.handle, &family_count, families.data());
  // The renderer needs graphics on the same queue as compute, so a combined family wins.
  std::optional<uint32_t> chosen;
  for (const VkQueueFlags wanted :
       {VkQueueFlags{VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT}, VkQueueFlags{VK_QUEUE_COMPUTE_BIT}}) {
    for (uint32_t i = 0; i < family_count && !chosen; ++i) {
      if (families[i].queueCount > 0 && (families[i].queueFlags & wanted) == wanted) {
        chosen = i;
      }
    }
    if (chosen) break;
  }
  if (!chosen) {
    throw Error("device '" + info_.name + "' has no compute queue family");
  }
  queue_family_ = *chosen;
  queue_has_graphics_ = (families[queue_family_].queueFlags & VK_QUEUE_GRAPHICS_BIT) != 0;
  timestamp_valid_bits_ = families[queue_family_].timestampValidBits;

  if (const auto missing = first_missing_feature(features_, supported_features(instance, info_))) {
    throw Error("device '" + info_.name + "' does not support requested feature " + *missing,
                VK_ERROR_FEATURE_NOT_PRESENT);
  }

  // Enable only what was asked for: extra features can change driver code paths and hide bugs.
  const std::vector<VkExtensionProperties> offered = detail::device_extensions(info_.handle);
  const FeatureAvailability a = availability(api_version_, offered);
  std::vector<const char*> extensions;
  VkPhysicalDevice16BitStorageFeatures storage16{};
  storage16.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_16BIT_STORAGE_FEATURES;
  storage16.storageBuffer16BitAccess = features_.storage_buffer_16bit_access ? VK_TRUE : VK_FALSE;
  VkPhysicalDeviceShaderFloat16Int8Features float16{};
  float16.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_FLOAT16_INT8_FEATURES;
  float16.shaderFloat16 = features_.shader_float16 ? VK_TRUE : VK_FALSE;
  VkPhysicalDeviceHostQueryResetFeatures host_reset{};
  host_reset.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_HOST_QUERY_RESET_FEATURES;
  host_reset.hostQueryReset = features_.host_query_reset ? VK_TRUE : VK_FALSE;

  VkPhysicalDeviceFeatures2 features2{};
  features2.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2;
  void** tail = &features2.pNext;
  const auto append = [&](auto& feature_struct) {
    *tail = &feature_struct;
    tail = &feature_struct.pNext;
  };
  if (features_.storage_buffer_16bit_access) {
    append(storage16);
  }
  if (features_.shader_float16) {
    append(float16);
    if (a.float16_extension) extensions.push_back(a.float16_extension);
  }
  if (features_.host_query_reset) {
    append(host_reset);
    if (a.host_reset_extension) extensions.push_back(a.host_reset_extension);
  }

  for (const std::string& name : options.extensions) {
    if (!detail::has_extension(offered, name.c_str())) {
      throw Error("device '" + info_.name + "' does not support extension " + name, VK_ERROR_EXTENSION_NOT_PRESENT);
    }
    extensions.push_back(name.c_str());
  }

  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue_info{};
  queue_info.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO;
  queue_info.queueFamilyIndex = queue_family_;
  queue_info.queueCount = 1;
  queue_info.pQueuePriorities = &priority;

  VkDeviceCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO;
  info.pNext = &features2;
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queue_info;
  info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();

  VkDevice device = VK_NULL_HANDLE;
  check(vkCreateDevice(info_.handle, &info, nullptr, &device), "vkCreateDevice");
  device_ = Handle<VkDevice, DeviceDestroy>(device, DeviceDestroy{});
  vkGetDeviceQueue(device, queue_family_, 0, &queue_);

  if (features_.host_query_reset) {
    const char* name = a.host_reset_extension ? "vkResetQueryPoolEXT" : "vkResetQueryPool";
    reset_query_pool_ = reinterpret_cast<PFN_vkResetQueryPool>(vkGetDeviceProcAddr(device, name));
    if (reset_query_pool_ == nullptr) {
      throw Error(std::string("vkGetDeviceProcAddr failed: ") + name + " not found", VK_ERROR_FEATURE_NOT_PRESENT);
    }
  }

  VkCommandPoolCreateInfo pool_info{};
  pool_info.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO;
  pool_info.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
  pool_info.queueFamilyIndex = queue_family_;
  VkCommandPool pool = VK_NULL_HANDLE;
  check(vkCreateCommandPool(device, &pool_info, nullptr, &pool), "vkCreateCommandPool");
  one_shot_pool_ = make_device_handle<VkCommandPool, vkDestroyCommandPool>(device, pool);
}

Device& Device::operator=(Device&& other) noexcept {
  if (this != &other) {
    // The pool must go before the device it belongs to; member-wise assignment would reverse that.
    one_shot_pool_.reset();
    device_ = std::move(other.device_);
    one_shot_pool_ = std::move(other.one_shot_pool_);
    info_ = std::move(other.info_);
    properties_ = other.properties_;
    memory_ = other.memory_;
    features_ = other.features_;
    api_version_ = other.api_version_;
    queue_family_ = other.queue_family_;
    queue_has_graphics_ = other.queue_has_graphics_;
    timestamp_valid_bits_ = other.timestamp_valid_bits_;
    queue_ = other.queue_;
    reset_query_pool_ = other.reset_query_pool_;
  }
  return *this;
}

Device::~Device() {
  if (device_) {
    // Objects still executing on the GPU must finish before their memory disappears.
    vkDeviceWaitIdle(device_.get());
  }
}

std::optional<uint32_t> Device::find_memory_type(uint32_t type_bits, VkMemoryPropertyFlags required) const noexcept {
  for (uint32_t i = 0; i < memory_.memoryTypeCount; ++i) {
    if ((type_bits & (1u << i)) != 0 && (memory_.memoryTypes[i].propertyFlags & required) == required) {
      return i;
    }
  }
  return std::nullopt;
}

void Device::wait_idle() const { check(vkDeviceWaitIdle(handle()), "vkDeviceWaitIdle"); }

void Device::submit(VkCommandBuffer command_buffer, VkFence fence) const {
  VkSubmitInfo submit{};
  submit.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &command_buffer;
  check(vkQueueSubmit(queue_, 1, &submit, fence), "vkQueueSubmit");
}

}  // namespace fcomb::vk
