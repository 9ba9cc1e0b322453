// A VkSampler: filters, mipmap mode, address modes and the LOD range, owned (RAII).
#pragma once

#include "fcomb/vk/device.hpp"

namespace fcomb::vk {

struct SamplerDesc {
  VkFilter mag_filter = VK_FILTER_LINEAR;
  VkFilter min_filter = VK_FILTER_LINEAR;
  VkSamplerMipmapMode mipmap_mode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
  VkSamplerAddressMode address_u = VK_SAMPLER_ADDRESS_MODE_REPEAT;
  VkSamplerAddressMode address_v = VK_SAMPLER_ADDRESS_MODE_REPEAT;
  float max_lod = VK_LOD_CLAMP_NONE;  // 0.25 with MIPMAP_MODE_NEAREST restricts sampling to level 0 (no mipmaps)
};

class Sampler {
 public:
  Sampler(const Device& device, const SamplerDesc& desc);
  VkSampler handle() const noexcept { return sampler_.get(); }

 private:
  DeviceHandle<VkSampler, vkDestroySampler> sampler_;
};

}  // namespace fcomb::vk
