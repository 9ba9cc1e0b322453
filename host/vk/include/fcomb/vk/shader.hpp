// SPIR-V loading and checking, and the VkShaderModule made from it.
// Bad input (wrong magic, size not a multiple of 4, unreadable file) fails here, before the driver sees it.
#pragma once

#include "fcomb/vk/device.hpp"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

namespace fcomb::vk {

inline constexpr uint32_t kSpirvMagic = 0x07230203;

// Throws Error unless words is non-empty SPIR-V in host byte order.
void check_spirv(std::span<const uint32_t> words);
// Size must be a multiple of 4; the result is checked with check_spirv.
std::vector<uint32_t> spirv_from_bytes(std::span<const std::byte> bytes);
std::vector<uint32_t> load_spirv(const std::filesystem::path& path);

class ShaderModule {
 public:
  ShaderModule(const Device& device, std::span<const uint32_t> words);
  ShaderModule(const Device& device, const std::filesystem::path& spv_path);
  VkShaderModule handle() const noexcept { return module_.get(); }

 private:
  DeviceHandle<VkShaderModule, vkDestroyShaderModule> module_;
};

}  // namespace fcomb::vk
