// Puts finished 8-bit sRGB frames on the window: host-visible staging buffer -> vkCmdCopyBufferToImage into the
// acquired swapchain image -> present. A copy converts nothing, so the window shows exactly the bytes the PNG
// encoder (render::to_srgb8) produced; the swapchain format is 8-bit BGRA or RGBA, UNORM preferred (no driver
// conversion anywhere), SRGB accepted (copies ignore the encoding and the presentation engine reads sRGB either way),
// colour space SRGB_NONLINEAR. Out-of-date and suboptimal swapchains are rebuilt at the window's size.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "fcomb/vk/buffer.hpp"
#include "fcomb/vk/commands.hpp"
#include "fcomb/vk/device.hpp"
#include "fcomb/vk/semaphore.hpp"
#include "fcomb/vk/surface.hpp"
#include "fcomb/vk/swapchain.hpp"
#include "image/image_output.hpp"

namespace fcomb::view {

class Presenter {
 public:
  // `device` and `surface` must outlive the presenter. Throws vk::UnsupportedError when the surface cannot take
  // transfer writes or offers no 8-bit BGRA/RGBA format.
  Presenter(const vk::Device& device, const vk::Surface& surface, VkExtent2D wanted);
  ~Presenter();

  VkExtent2D extent() const { return swapchain_->extent(); }
  VkFormat format() const { return swapchain_->format(); }
  // Whether present() can also read the image back (the surface allows TRANSFER_SRC on swapchain images).
  bool can_read_back() const { return (swapchain_->usage() & VK_IMAGE_USAGE_TRANSFER_SRC_BIT) != 0; }

  // Rebuilds the swapchain for the window's new size (waits for the queue to go idle first).
  void recreate(VkExtent2D wanted);

  // `frame` must be extent()-sized. With `read_back`, the presented image is copied back from the swapchain image
  // itself (after the frame's copy, before present) into it. Returns false when the swapchain was out of date or
  // suboptimal: the frame may not have been shown; recreate() and draw again.
  bool present(const render::Rgb8Image& frame, render::Rgb8Image* read_back);

 private:
  void make_buffers();

  const vk::Device& device_;
  const vk::Surface& surface_;
  std::unique_ptr<vk::Swapchain> swapchain_;
  vk::CommandPool pool_;
  VkCommandBuffer cb_ = VK_NULL_HANDLE;
  vk::Fence done_;  // signalled: the previous frame's copy finished, the staging buffer is free
  vk::Semaphore acquired_;
  // One per swapchain image: present waits on it, and it is reused only once that image is acquired again.
  std::vector<std::unique_ptr<vk::Semaphore>> copied_;
  std::optional<vk::Buffer> staging_;
  std::optional<vk::Buffer> readback_;
};

}  // namespace fcomb::view
