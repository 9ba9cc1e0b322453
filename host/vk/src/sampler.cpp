#include "fcomb/vk/sampler.hpp"

#include "fcomb/vk/error.hpp"

namespace fcomb::vk {

Sampler::Sampler(const Device& device, const SamplerDesc& desc) {
  VkSamplerCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO;
  info.magFilter = desc.mag_filter;
  info.minFilter = desc.min_filter;
  info.mipmapMode = desc.mipmap_mode;
  info.addressModeU = desc.address_u;
  info.addressModeV = desc.address_v;
  info.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
  info.minLod = 0.0f;
  info.maxLod = desc.max_lod;
  info.borderColor = VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK;
  VkSampler sampler = VK_NULL_HANDLE;
  check(vkCreateSampler(device.handle(), &info, nullptr, &sampler), "vkCreateSampler");
  sampler_ = make_device_handle<VkSampler, vkDestroySampler>(device.handle(), sampler);
}

}  // namespace fcomb::vk
