// Inside fcomb::vk only: Vulkan's two-call enumeration (ask for the count, then fill), and extension lookups on
// its results, written once for every vkEnumerate* / vkGet*s the layer calls.
#pragma once

#include "fcomb/vk/error.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

namespace fcomb::vk::detail {

// enumerate<T>(vkFoo, "vkFoo", a, b) calls vkFoo(a, b, &count, nullptr), then vkFoo(a, b, &count, data).
template <typename T, typename F, typename... Args>
std::vector<T> enumerate(F f, const char* what, Args... args) {
  uint32_t count = 0;
  check(f(args..., &count, nullptr), what);
  std::vector<T> out(count);
  check(f(args..., &count, out.data()), what);
  out.resize(count);
  return out;
}

inline bool has_extension(const std::vector<VkExtensionProperties>& extensions, const char* name) {
  return std::any_of(extensions.begin(), extensions.end(),
                     [&](const VkExtensionProperties& e) { return std::strcmp(e.extensionName, name) == 0; });
}

inline std::vector<VkExtensionProperties> device_extensions(VkPhysicalDevice device) {
  return enumerate<VkExtensionProperties>(vkEnumerateDeviceExtensionProperties, "vkEnumerateDeviceExtensionProperties",
                                          device, static_cast<const char*>(nullptr));
}

}  // namespace fcomb::vk::detail
