// Error type and VkResult checking for the fcomb Vulkan layer.
// Every failing Vulkan call becomes a one-line fcomb::vk::Error naming the call and the result.
#pragma once

#include <vulkan/vulkan.h>

#include <stdexcept>
#include <string>

namespace fcomb::vk {

class Error : public std::runtime_error {
 public:
  // result stays VK_SUCCESS for failures that are not a Vulkan return code (missing feature, bad SPIR-V...).
  explicit Error(const std::string& message, VkResult result = VK_SUCCESS);
  VkResult result() const noexcept { return result_; }

 private:
  VkResult result_;
};

// A capability the device or the surface lacks (it cannot present to the surface, the surface has no area or does
// not offer the usage or format needed): not a failed call and not a misuse by the caller, so a program that took
// the device and window from its user reports it as bad input.
class UnsupportedError : public Error {
 public:
  explicit UnsupportedError(const std::string& message) : Error(message) {}
};

// "VK_ERROR_DEVICE_LOST"; unknown values print as "VkResult(<n>)".
std::string result_name(VkResult result);

// Throws "<call> failed: <VkResult name>" for anything but VK_SUCCESS.
// VK_INCOMPLETE and other positive codes count as failures too: the layer never asks for partial results.
void check(VkResult result, const char* call);

}  // namespace fcomb::vk
