#include "fcomb/vk/image.hpp"

#include "fcomb/vk/commands.hpp"
#include "fcomb/vk/error.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace fcomb::vk {

Image::Image(const Device& device, const ImageDesc& desc) : desc_(desc) {
  const VkDevice dev = device.handle();
  const uint32_t max_dim = device.limits().maxImageDimension2D;
  if (desc.width == 0 || desc.height == 0 || desc.width > max_dim || desc.height > max_dim) {
    throw Error("Image: " + std::to_string(desc.width) + "x" + std::to_string(desc.height) + " is outside 1.." +
                    std::to_string(max_dim) + " (maxImageDimension2D of '" + device.info().name + "')",
                VK_ERROR_FORMAT_NOT_SUPPORTED);
  }
  if (desc.mip_levels == 0 || desc.mip_levels > 32) {
    throw Error("Image: mip_levels " + std::to_string(desc.mip_levels) + " is outside 1..32",
                VK_ERROR_FORMAT_NOT_SUPPORTED);
  }
  if ((supported_sample_counts(device, desc.format, desc.usage) & desc.samples) == 0) {
    throw Error("Image: format " + std::to_string(desc.format) + " with usage 0x" + std::to_string(desc.usage) +
                    " does not support " + std::to_string(desc.samples) + " samples on '" + device.info().name + "'",
                VK_ERROR_FORMAT_NOT_SUPPORTED);
  }

  VkImageCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO;
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = desc.format;
  info.extent = {desc.width, desc.height, 1};
  info.mipLevels = desc.mip_levels;
  info.arrayLayers = 1;
  info.samples = desc.samples;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = desc.usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkImage image = VK_NULL_HANDLE;
  check(vkCreateImage(dev, &info, nullptr, &image), "vkCreateImage");
  image_ = make_device_handle<VkImage, vkDestroyImage>(dev, image);

  VkMemoryRequirements req{};
  vkGetImageMemoryRequirements(dev, image, &req);
  auto type = device.find_memory_type(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  if (!type) type = device.find_memory_type(req.memoryTypeBits, 0);
  if (!type) {
    throw Error("Image: no memory type in memoryTypeBits 0x" + std::to_string(req.memoryTypeBits),
                VK_ERROR_OUT_OF_DEVICE_MEMORY);
  }
  VkMemoryAllocateInfo alloc{};
  alloc.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
  alloc.allocationSize = req.size;
  alloc.memoryTypeIndex = *type;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  check(vkAllocateMemory(dev, &alloc, nullptr, &memory), "vkAllocateMemory");
  memory_ = make_device_handle<VkDeviceMemory, vkFreeMemory>(dev, memory);
  check(vkBindImageMemory(dev, image, memory, 0), "vkBindImageMemory");

  VkImageViewCreateInfo view_info{};
  view_info.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO;
  view_info.image = image;
  view_info.viewType = VK_IMAGE_VIEW_TYPE_2D;
  view_info.format = desc.format;
  view_info.subresourceRange = {desc.aspect, 0, desc.mip_levels, 0, 1};
  VkImageView view = VK_NULL_HANDLE;
  check(vkCreateImageView(dev, &view_info, nullptr, &view), "vkCreateImageView");
  view_ = make_device_handle<VkImageView, vkDestroyImageView>(dev, view);
}

bool supports_optimal_features(const Device& device, VkFormat format, VkFormatFeatureFlags features) {
  VkFormatProperties props{};
  vkGetPhysicalDeviceFormatProperties(device.physical_device(), format, &props);
  return (props.optimalTilingFeatures & features) == features;
}

std::optional<VkFormat> first_supported_format(const Device& device, std::span<const VkFormat> candidates,
                                               VkFormatFeatureFlags features) {
  for (const VkFormat f : candidates) {
    if (supports_optimal_features(device, f, features)) return f;
  }
  return std::nullopt;
}

VkSampleCountFlags supported_sample_counts(const Device& device, VkFormat format, VkImageUsageFlags usage) {
  VkImageFormatProperties props{};
  const VkResult r = vkGetPhysicalDeviceImageFormatProperties(device.physical_device(), format, VK_IMAGE_TYPE_2D,
                                                              VK_IMAGE_TILING_OPTIMAL, usage, 0, &props);
  if (r == VK_ERROR_FORMAT_NOT_SUPPORTED) return 0;
  check(r, "vkGetPhysicalDeviceImageFormatProperties");
  return props.sampleCounts;
}

uint32_t texel_size(VkFormat format) {
  switch (format) {
    case VK_FORMAT_R8G8B8A8_UNORM:
    case VK_FORMAT_R8G8B8A8_SRGB:
    case VK_FORMAT_B8G8R8A8_UNORM:
    case VK_FORMAT_B8G8R8A8_SRGB:
    case VK_FORMAT_R32_SFLOAT: return 4;
    case VK_FORMAT_R16G16B16A16_SFLOAT:
    case VK_FORMAT_R16G16B16A16_UNORM: return 8;
    case VK_FORMAT_R32G32B32A32_SFLOAT: return 16;
    default: throw Error("texel_size: format " + std::to_string(format) + " is not one fcomb reads back or uploads");
  }
}

namespace barrier {
namespace {

void levels(VkCommandBuffer cb, VkImage image, VkImageAspectFlags aspect, uint32_t mip_levels, VkImageLayout old_layout,
            VkImageLayout new_layout, VkPipelineStageFlags src_stage, VkAccessFlags src_access,
            VkPipelineStageFlags dst_stage, VkAccessFlags dst_access) {
  VkImageMemoryBarrier b{};
  b.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER;
  b.srcAccessMask = src_access;
  b.dstAccessMask = dst_access;
  b.oldLayout = old_layout;
  b.newLayout = new_layout;
  b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image;
  b.subresourceRange = {aspect, 0, mip_levels, 0, 1};
  vkCmdPipelineBarrier(cb, src_stage, dst_stage, 0, 0, nullptr, 0, nullptr, 1, &b);
}

}  // namespace

void image(VkCommandBuffer cb, const Image& image, VkImageLayout old_layout, VkImageLayout new_layout,
           VkPipelineStageFlags src_stage, VkAccessFlags src_access, VkPipelineStageFlags dst_stage,
           VkAccessFlags dst_access) {
  levels(cb, image.handle(), image.desc().aspect, image.desc().mip_levels, old_layout, new_layout, src_stage,
         src_access, dst_stage, dst_access);
}

void color_image(VkCommandBuffer cb, VkImage image, VkImageLayout old_layout, VkImageLayout new_layout,
                 VkPipelineStageFlags src_stage, VkAccessFlags src_access, VkPipelineStageFlags dst_stage,
                 VkAccessFlags dst_access) {
  levels(cb, image, VK_IMAGE_ASPECT_COLOR_BIT, 1, old_layout, new_layout, src_stage, src_access, dst_stage, dst_access);
}

}  // namespace barrier

void copy_buffer_to_mips(VkCommandBuffer cb, const Buffer& buffer, const Image& image,
                         std::span<const VkDeviceSize> offsets) {
  const ImageDesc& d = image.desc();
  if (d.samples != VK_SAMPLE_COUNT_1_BIT || d.aspect != VK_IMAGE_ASPECT_COLOR_BIT || offsets.size() != d.mip_levels) {
    throw Error("copy_buffer_to_mips: needs a single-sample colour image and one offset per mip level");
  }
  if (!(buffer.usage() & VK_BUFFER_USAGE_TRANSFER_SRC_BIT)) {
    throw Error("copy_buffer_to_mips: the buffer needs TRANSFER_SRC usage");
  }
  std::vector<VkBufferImageCopy> regions;
  for (uint32_t level = 0; level < d.mip_levels; ++level) {
    const uint32_t w = std::max(d.width >> level, 1u);
    const uint32_t h = std::max(d.height >> level, 1u);
    const VkDeviceSize bytes = VkDeviceSize{w} * h * texel_size(d.format);
    if (offsets[level] > buffer.size() || bytes > buffer.size() - offsets[level]) {
      throw Error("copy_buffer_to_mips: level " + std::to_string(level) + " runs past the buffer");
    }
    VkBufferImageCopy r{};
    r.bufferOffset = offsets[level];
    r.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, 1};
    r.imageExtent = {w, h, 1};
    regions.push_back(r);
  }
  vkCmdCopyBufferToImage(cb, buffer.handle(), image.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                         static_cast<uint32_t>(regions.size()), regions.data());
}

void copy_image_to_buffer(VkCommandBuffer cb, const Image& image, VkImageLayout layout, const Buffer& buffer) {
  const ImageDesc& d = image.desc();
  if (d.samples != VK_SAMPLE_COUNT_1_BIT || d.aspect != VK_IMAGE_ASPECT_COLOR_BIT) {
    throw Error("copy_image_to_buffer: only single-sample colour images can be copied (resolve first)");
  }
  const VkDeviceSize bytes = VkDeviceSize{d.width} * d.height * texel_size(d.format);
  if (buffer.size() < bytes || !(buffer.usage() & VK_BUFFER_USAGE_TRANSFER_DST_BIT)) {
    throw Error("copy_image_to_buffer: buffer needs TRANSFER_DST usage and " + std::to_string(bytes) + " bytes");
  }
  VkBufferImageCopy region{};
  region.bufferOffset = 0;
  region.bufferRowLength = 0;  // 0 = tightly packed: the copy, not the driver's row pitch, defines the layout
  region.bufferImageHeight = 0;
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageOffset = {0, 0, 0};
  region.imageExtent = {d.width, d.height, 1};
  vkCmdCopyImageToBuffer(cb, image.handle(), layout, buffer.handle(), 1, &region);
  barrier::transfer_to_host(cb);
}

namespace {

VkBufferImageCopy whole_color_image(VkExtent2D extent) {
  VkBufferImageCopy region{};
  region.bufferOffset = 0;
  region.bufferRowLength = 0;  // tightly packed
  region.bufferImageHeight = 0;
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageOffset = {0, 0, 0};
  region.imageExtent = {extent.width, extent.height, 1};
  return region;
}

void check_copy_buffer(const Buffer& buffer, VkExtent2D extent, uint32_t texel_bytes, VkBufferUsageFlags usage,
                       const char* what) {
  const VkDeviceSize bytes = VkDeviceSize{extent.width} * extent.height * texel_bytes;
  if (buffer.size() < bytes || !(buffer.usage() & usage)) {
    throw Error(std::string(what) + ": buffer needs the transfer usage and " + std::to_string(bytes) + " bytes");
  }
}

}  // namespace

void copy_buffer_to_color_image(VkCommandBuffer cb, const Buffer& buffer, VkImage image, VkExtent2D extent,
                                uint32_t texel_bytes) {
  check_copy_buffer(buffer, extent, texel_bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, "copy_buffer_to_color_image");
  const VkBufferImageCopy region = whole_color_image(extent);
  vkCmdCopyBufferToImage(cb, buffer.handle(), image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
}

void copy_color_image_to_buffer(VkCommandBuffer cb, VkImage image, VkExtent2D extent, uint32_t texel_bytes,
                                VkImageLayout layout, const Buffer& buffer) {
  check_copy_buffer(buffer, extent, texel_bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, "copy_color_image_to_buffer");
  const VkBufferImageCopy region = whole_color_image(extent);
  vkCmdCopyImageToBuffer(cb, image, layout, buffer.handle(), 1, &region);
  barrier::transfer_to_host(cb);
}

}  // namespace fcomb::vk
