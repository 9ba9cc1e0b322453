#include "render/render_targets.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <string>

#include <fmt/format.h>
#include <glm/gtc/packing.hpp>

#include "scene/input_error.hpp"

namespace fcomb::render {
namespace {

constexpr VkImageUsageFlags kResultUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
// Multisampled attachments are never read outside the pass: transient lets tiled GPUs keep them on chip.
constexpr VkImageUsageFlags kMsaaColorUsage =
    VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT;
constexpr VkImageUsageFlags kDepthUsage =
    VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT;

VkImageAspectFlags depth_aspect(VkFormat f) {
  return f == VK_FORMAT_D24_UNORM_S8_UINT || f == VK_FORMAT_D32_SFLOAT_S8_UINT
             ? VkImageAspectFlags{VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT}
             : VkImageAspectFlags{VK_IMAGE_ASPECT_DEPTH_BIT};
}

vk::RenderPassDesc pass_desc(const TargetFormats& f, VkSampleCountFlagBits samples) {
  vk::RenderPassDesc d;
  d.color_format = f.color;
  d.depth_format = f.depth;
  d.samples = samples;
  d.color_final_layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  return d;
}

}  // namespace

void check_image_size(const vk::Device& device, uint32_t width, uint32_t height) {
  const auto& l = device.limits();
  const uint32_t max_w = std::min({kMaxImageSize, l.maxImageDimension2D, l.maxFramebufferWidth});
  const uint32_t max_h = std::min({kMaxImageSize, l.maxImageDimension2D, l.maxFramebufferHeight});
  if (width == 0 || height == 0 || width > max_w || height > max_h) {
    throw InputError(
        fmt::format("image size {}x{} is outside 1x1 .. {}x{} (this device's limit)", width, height, max_w, max_h));
  }
}

TargetFormats choose_formats(const vk::Device& device) {
  TargetFormats f;
  const std::array<VkFormat, 2> colors{VK_FORMAT_R32G32B32A32_SFLOAT, VK_FORMAT_R16G16B16A16_SFLOAT};
  for (VkFormat c : colors) {
    if (vk::supports_optimal_features(device, c,
                                      VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_TRANSFER_SRC_BIT)) {
      f.color = c;
      break;
    }
  }
  const std::array<VkFormat, 3> depths{VK_FORMAT_D32_SFLOAT, VK_FORMAT_D24_UNORM_S8_UINT, VK_FORMAT_D16_UNORM};
  const auto depth = vk::first_supported_format(device, depths, VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT);
  if (f.color == VK_FORMAT_UNDEFINED || !depth) {
    throw InputError(fmt::format("device '{}' cannot render to a float colour or a depth format", device.info().name));
  }
  f.depth = *depth;
  return f;
}

uint64_t target_bytes(const TargetFormats& f, uint32_t width, uint32_t height, VkSampleCountFlagBits samples) {
  const uint64_t pixels = uint64_t{width} * height;
  const uint64_t color = vk::texel_size(f.color);
  const uint64_t depth = f.depth == VK_FORMAT_D16_UNORM ? 2 : (f.depth == VK_FORMAT_D32_SFLOAT_S8_UINT ? 8 : 4);
  const uint64_t s = static_cast<uint64_t>(samples);
  return pixels * ((color + depth) * s + (s > 1 ? color : 0) + color);
}

void check_target_memory(const vk::Device& device, const TargetFormats& f, uint32_t width, uint32_t height,
                         VkSampleCountFlagBits samples) {
  const auto& mem = device.memory_properties();
  uint64_t heap = 0;
  for (uint32_t i = 0; i < mem.memoryHeapCount; ++i) {
    if (mem.memoryHeaps[i].flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT) heap = std::max(heap, mem.memoryHeaps[i].size);
  }
  const uint64_t need = target_bytes(f, width, height, samples);
  if (heap > 0 && need > heap / 2) {
    throw InputError(
        fmt::format("{}x{} at {}x MSAA needs {} MiB of render targets; '{}' has a {} MiB heap (use a "
                    "smaller size or fewer --samples)",
                    width, height, static_cast<uint32_t>(samples), need >> 20, device.info().name, heap >> 20));
  }
}

VkSampleCountFlags usable_sample_counts(const vk::Device& device, const TargetFormats& f) {
  const auto& l = device.limits();
  return l.framebufferColorSampleCounts & l.framebufferDepthSampleCounts &
         vk::supported_sample_counts(device, f.color, kMsaaColorUsage) &
         vk::supported_sample_counts(device, f.depth, kDepthUsage);
}

VkSampleCountFlagBits choose_samples(const vk::Device& device, const TargetFormats& f,
                                     std::optional<uint32_t> requested) {
  const VkSampleCountFlags usable = usable_sample_counts(device, f) | VK_SAMPLE_COUNT_1_BIT;
  if (!requested) return (usable & VK_SAMPLE_COUNT_4_BIT) ? VK_SAMPLE_COUNT_4_BIT : VK_SAMPLE_COUNT_1_BIT;
  const uint32_t n = *requested;
  if (n == 0 || n > 64 || !std::has_single_bit(n) || !(usable & n)) {
    std::string list;
    for (uint32_t s = 1; s <= 64; s <<= 1) {
      if (usable & s) list += (list.empty() ? "" : ", ") + std::to_string(s);
    }
    throw InputError(fmt::format("--samples {} is not supported by '{}' (supported: {})", n, device.info().name, list));
  }
  return static_cast<VkSampleCountFlagBits>(n);
}

namespace {

TargetFormats formats_with(const vk::Device& device, VkFormat color) {
  TargetFormats f = choose_formats(device);
  if (color == VK_FORMAT_UNDEFINED) return f;
  if (color != VK_FORMAT_R32G32B32A32_SFLOAT && color != VK_FORMAT_R16G16B16A16_SFLOAT) {
    throw InputError(fmt::format("colour format {} is not a float target read_result reads", static_cast<int>(color)));
  }
  if (!vk::supports_optimal_features(device, color,
                                     VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_TRANSFER_SRC_BIT)) {
    throw InputError(
        fmt::format("device '{}' cannot render to colour format {}", device.info().name, static_cast<int>(color)));
  }
  f.color = color;
  return f;
}

}  // namespace

RenderTargets::RenderTargets(const vk::Device& device, uint32_t width, uint32_t height, VkSampleCountFlagBits samples,
                             VkFormat color_format)
    : formats_(formats_with(device, color_format)),
      samples_(samples),
      pass_(device, pass_desc(formats_, samples)),
      color_(device, {formats_.color, width, height, samples == VK_SAMPLE_COUNT_1_BIT ? kResultUsage : kMsaaColorUsage,
                      samples}),
      depth_(device, {formats_.depth, width, height, kDepthUsage, samples, depth_aspect(formats_.depth)}),
      resolve_(samples == VK_SAMPLE_COUNT_1_BIT
                   ? std::nullopt
                   : std::optional<vk::Image>(std::in_place, device,
                                              vk::ImageDesc{formats_.color, width, height, kResultUsage})),
      framebuffer_(device, pass_,
                   resolve_ ? std::vector<const vk::Image*>{&color_, &depth_, &*resolve_}
                            : std::vector<const vk::Image*>{&color_, &depth_}),
      readback_(vk::Buffer::host_visible(device, VkDeviceSize{width} * height * vk::texel_size(formats_.color),
                                         VK_BUFFER_USAGE_TRANSFER_DST_BIT)) {}

void RenderTargets::record_readback(VkCommandBuffer cb) const {
  vk::copy_image_to_buffer(cb, result(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback_);
}

FloatImage RenderTargets::read_result() const {
  const VkExtent2D e = extent();
  FloatImage img(e.width, e.height);
  if (formats_.color == VK_FORMAT_R32G32B32A32_SFLOAT) {
    readback_.read_bytes(img.rgba.data(), img.rgba.size() * sizeof(float));
  } else {
    std::vector<uint16_t> half(img.rgba.size());
    readback_.read_bytes(half.data(), half.size() * sizeof(uint16_t));
    for (std::size_t i = 0; i < half.size(); ++i) img.rgba[i] = glm::unpackHalf1x16(half[i]);
  }
  return img;
}

}  // namespace fcomb::render
