// 2D images with their own memory and one image view, format/sample-count queries, layout barriers and readback.
// What a headless renderer needs: colour/depth attachments (optionally multisampled) and a copy back to a buffer.
#pragma once

#include "fcomb/vk/buffer.hpp"
#include "fcomb/vk/device.hpp"

#include <optional>
#include <span>

namespace fcomb::vk {

struct ImageDesc {
  VkFormat format = VK_FORMAT_UNDEFINED;
  uint32_t width = 0;
  uint32_t height = 0;
  VkImageUsageFlags usage = 0;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  // COLOR, DEPTH or DEPTH|STENCIL; the view covers every aspect given here.
  VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
  uint32_t mip_levels = 1;  // the view covers them all (sampled textures with a mip chain)
};

// Optimal tiling, desc.mip_levels mip levels, one layer, exclusive to the device's queue, created in
// VK_IMAGE_LAYOUT_UNDEFINED. Memory: DEVICE_LOCAL preferred, any type the image accepts otherwise (lavapipe has only
// one).
class Image {
 public:
  // Checks width/height against maxImageDimension2D and the sample count against the format first, so a too large
  // or unsupported request is an Error naming the limit rather than a driver failure.
  Image(const Device& device, const ImageDesc& desc);

  VkImage handle() const noexcept { return image_.get(); }
  VkImageView view() const noexcept { return view_.get(); }
  const ImageDesc& desc() const noexcept { return desc_; }
  VkExtent2D extent() const noexcept { return {desc_.width, desc_.height}; }

 private:
  ImageDesc desc_;
  DeviceHandle<VkDeviceMemory, vkFreeMemory> memory_;
  DeviceHandle<VkImage, vkDestroyImage> image_;         // after memory_: destroyed before it
  DeviceHandle<VkImageView, vkDestroyImageView> view_;  // last: destroyed first
};

// Whether `format` with optimal tiling has every bit of `features`.
bool supports_optimal_features(const Device& device, VkFormat format, VkFormatFeatureFlags features);
// First of `candidates` supporting `features` with optimal tiling (e.g. a depth format); nullopt if none.
std::optional<VkFormat> first_supported_format(const Device& device, std::span<const VkFormat> candidates,
                                               VkFormatFeatureFlags features);
// Sample counts a 2D optimal image of this format and usage supports (vkGetPhysicalDeviceImageFormatProperties),
// 0 when the combination is unsupported at all.
VkSampleCountFlags supported_sample_counts(const Device& device, VkFormat format, VkImageUsageFlags usage);

// Bytes per texel for the uncompressed colour formats the layer reads back; throws Error for others.
uint32_t texel_size(VkFormat format);

namespace barrier {
// Image layout transition over the whole image (all aspects of desc().aspect).
void image(VkCommandBuffer cb, const Image& image, VkImageLayout old_layout, VkImageLayout new_layout,
           VkPipelineStageFlags src_stage, VkAccessFlags src_access, VkPipelineStageFlags dst_stage,
           VkAccessFlags dst_access);
// The same for a colour image the layer does not own (a swapchain image): one mip level, one layer.
void color_image(VkCommandBuffer cb, VkImage image, VkImageLayout old_layout, VkImageLayout new_layout,
                 VkPipelineStageFlags src_stage, VkAccessFlags src_access, VkPipelineStageFlags dst_stage,
                 VkAccessFlags dst_access);
}  // namespace barrier

// Buffer -> every mip level of a single-sample colour image in TRANSFER_DST_OPTIMAL; level i's texels tightly packed
// at offsets[i]. The buffer needs TRANSFER_SRC usage and the bytes (Error otherwise).
void copy_buffer_to_mips(VkCommandBuffer cb, const Buffer& buffer, const Image& image,
                         std::span<const VkDeviceSize> offsets);

// Records a tightly packed copy (row pitch = width * texel size, whatever the driver's image layout) of a
// single-sample colour image in `layout` (TRANSFER_SRC_OPTIMAL or GENERAL) into `buffer` at offset 0, followed by
// the transfer -> host barrier. The buffer needs TRANSFER_DST usage and width*height*texel_size bytes.
void copy_image_to_buffer(VkCommandBuffer cb, const Image& image, VkImageLayout layout, const Buffer& buffer);

// For colour images the layer does not own (swapchain images), tightly packed at offset 0, `texel_bytes` per texel:
// buffer -> image in TRANSFER_DST_OPTIMAL, and image in `layout` -> buffer followed by the transfer -> host barrier.
// The buffer needs TRANSFER_SRC / TRANSFER_DST usage and width*height*texel_bytes bytes (Error otherwise).
void copy_buffer_to_color_image(VkCommandBuffer cb, const Buffer& buffer, VkImage image, VkExtent2D extent,
                                uint32_t texel_bytes);
void copy_color_image_to_buffer(VkCommandBuffer cb, VkImage image, VkExtent2D extent, uint32_t texel_bytes,
                                VkImageLayout layout, const Buffer& buffer);

}  // namespace fcomb::vk
