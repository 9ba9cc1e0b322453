// The offscreen attachments of one image size and sample count: linear float colour (multisampled when MSAA is on,
// resolved into a single-sample image), depth, the render pass and framebuffer over them, and the host-visible
// buffer the result is copied into.
//
// Colour is R32G32B32A32_SFLOAT (R16G16B16A16_SFLOAT if the device cannot render or multisample it): linear light,
// no clamping, so EXR output and the image metrics see the shader's values; sRGB encoding for PNG happens on the
// host (image/srgb.hpp), exactly and identically on every device.
#pragma once

#include <optional>

#include "fcomb/vk/buffer.hpp"
#include "fcomb/vk/device.hpp"
#include "fcomb/vk/image.hpp"
#include "fcomb/vk/render_pass.hpp"
#include "image/float_image.hpp"

namespace fcomb::render {

inline constexpr uint32_t kMaxImageSize = 16384;

// Throws InputError unless 1 <= width, height <= min(kMaxImageSize, maxImageDimension2D, maxFramebuffer*).
void check_image_size(const vk::Device& device, uint32_t width, uint32_t height);

struct TargetFormats {
  VkFormat color = VK_FORMAT_UNDEFINED;
  VkFormat depth = VK_FORMAT_UNDEFINED;
};

// Bytes the targets of this size need (colour and depth per sample, resolve, readback buffer) - an estimate that
// ignores alignment padding.
uint64_t target_bytes(const TargetFormats& formats, uint32_t width, uint32_t height, VkSampleCountFlagBits samples);
// Throws InputError when target_bytes exceeds half the largest device-local heap, before anything is allocated:
// a clear message instead of VK_ERROR_OUT_OF_DEVICE_MEMORY halfway through.
void check_target_memory(const vk::Device& device, const TargetFormats& formats, uint32_t width, uint32_t height,
                         VkSampleCountFlagBits samples);
// Throws InputError when the device has no renderable float colour or depth format.
TargetFormats choose_formats(const vk::Device& device);

// Sample counts usable for both attachments (framebuffer limits and the formats' image limits).
VkSampleCountFlags usable_sample_counts(const vk::Device& device, const TargetFormats& formats);
// requested: --samples (must be usable, else InputError listing the usable ones); none: 4 if usable, else 1.
VkSampleCountFlagBits choose_samples(const vk::Device& device, const TargetFormats& formats,
                                     std::optional<uint32_t> requested);

class RenderTargets {
 public:
  // color_format: VK_FORMAT_UNDEFINED takes choose_formats' colour; R32G32B32A32_SFLOAT or R16G16B16A16_SFLOAT (the
  // fragment bench's target breakdown) must support colour attachment and transfer source; anything else is an
  // InputError.
  RenderTargets(const vk::Device& device, uint32_t width, uint32_t height, VkSampleCountFlagBits samples,
                VkFormat color_format = VK_FORMAT_UNDEFINED);

  const vk::RenderPass& pass() const { return pass_; }
  const vk::Framebuffer& framebuffer() const { return framebuffer_; }
  VkExtent2D extent() const { return color_.extent(); }
  VkSampleCountFlagBits samples() const { return samples_; }
  const TargetFormats& formats() const { return formats_; }
  const vk::Image& result() const { return resolve_ ? *resolve_ : color_; }
  // Records the copy of the result (in TRANSFER_SRC_OPTIMAL after the pass) into the readback buffer.
  void record_readback(VkCommandBuffer cb) const;
  // After the submission completed: the pixels as RGBA float (converting from half floats if needed).
  FloatImage read_result() const;

 private:
  TargetFormats formats_;
  VkSampleCountFlagBits samples_;
  vk::RenderPass pass_;
  vk::Image color_;
  vk::Image depth_;
  std::optional<vk::Image> resolve_;
  vk::Framebuffer framebuffer_;
  vk::Buffer readback_;
};

}  // namespace fcomb::render
