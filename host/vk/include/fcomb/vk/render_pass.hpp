// Single-subpass render pass for offscreen rendering (colour + optional depth, optional MSAA resolve) and the
// framebuffer that binds images to it. No WSI: the colour result ends in a layout ready for a copy to a buffer.
#pragma once

#include "fcomb/vk/device.hpp"
#include "fcomb/vk/image.hpp"

#include <array>
#include <vector>

namespace fcomb::vk {

struct RenderPassDesc {
  VkFormat color_format = VK_FORMAT_R32G32B32A32_SFLOAT;
  VkFormat depth_format = VK_FORMAT_UNDEFINED;  // UNDEFINED: no depth attachment
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  // Layout of the single-sample result (the colour attachment at 1x, the resolve attachment at >1x) after the
  // pass; the outgoing dependency makes it visible to transfer reads.
  VkImageLayout color_final_layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
};

// Attachment order, as the framebuffer must list its views: colour, [depth], [resolve when samples > 1].
// Every attachment is cleared on load; only the single-sample colour result is stored (multisampled colour and
// depth are DONT_CARE, so tiled GPUs never write them out).
class RenderPass {
 public:
  RenderPass(const Device& device, const RenderPassDesc& desc);
  VkRenderPass handle() const noexcept { return pass_.get(); }
  const RenderPassDesc& desc() const noexcept { return desc_; }
  bool has_depth() const noexcept { return desc_.depth_format != VK_FORMAT_UNDEFINED; }
  bool resolves() const noexcept { return desc_.samples != VK_SAMPLE_COUNT_1_BIT; }
  uint32_t attachment_count() const noexcept { return 1u + (has_depth() ? 1u : 0u) + (resolves() ? 1u : 0u); }

  // vkCmdBeginRenderPass over the whole framebuffer with these clears (depth cleared to `depth`), inline contents.
  void begin(VkCommandBuffer cb, VkFramebuffer framebuffer, VkExtent2D extent, const std::array<float, 4>& color,
             float depth = 1.0f) const;
  static void end(VkCommandBuffer cb) { vkCmdEndRenderPass(cb); }

 private:
  RenderPassDesc desc_;
  DeviceHandle<VkRenderPass, vkDestroyRenderPass> pass_;
};

class Framebuffer {
 public:
  // `attachments` in RenderPass order; every image must be width x height.
  Framebuffer(const Device& device, const RenderPass& pass, const std::vector<const Image*>& attachments);
  VkFramebuffer handle() const noexcept { return framebuffer_.get(); }
  VkExtent2D extent() const noexcept { return extent_; }

 private:
  VkExtent2D extent_{};
  DeviceHandle<VkFramebuffer, vkDestroyFramebuffer> framebuffer_;
};

}  // namespace fcomb::vk
