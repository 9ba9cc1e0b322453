#include "view/presenter.hpp"

#include <array>

#include "fcomb/vk/error.hpp"
#include "fcomb/vk/image.hpp"

namespace fcomb::view {
namespace {

constexpr uint32_t kTexelBytes = 4;

vk::SwapchainDesc swapchain_desc(VkExtent2D wanted) {
  vk::SwapchainDesc d;
  d.extent = wanted;
  d.formats = {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_B8G8R8A8_SRGB, VK_FORMAT_R8G8B8A8_SRGB};
  d.required_usage = VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  d.optional_usage = VK_IMAGE_USAGE_TRANSFER_SRC_BIT;  // --screenshot reads the presented image back
  d.present_mode = VK_PRESENT_MODE_FIFO_KHR;
  return d;
}

bool is_bgra(VkFormat f) { return f == VK_FORMAT_B8G8R8A8_UNORM || f == VK_FORMAT_B8G8R8A8_SRGB; }

}  // namespace

Presenter::Presenter(const vk::Device& device, const vk::Surface& surface, VkExtent2D wanted)
    : device_(device),
      surface_(surface),
      swapchain_(std::make_unique<vk::Swapchain>(device, surface, swapchain_desc(wanted))),
      pool_(device),
      cb_(pool_.allocate()),
      done_(device, /*signaled=*/true),
      acquired_(device) {
  make_buffers();
}

Presenter::~Presenter() {
  // The last present and copy may still be in flight; the swapchain and buffers must outlive them.
  vkDeviceWaitIdle(device_.handle());
}

void Presenter::make_buffers() {
  const VkExtent2D e = swapchain_->extent();
  const VkDeviceSize bytes = VkDeviceSize{e.width} * e.height * kTexelBytes;
  staging_.reset();
  readback_.reset();
  staging_.emplace(vk::Buffer::host_visible(device_, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT));
  if (can_read_back()) readback_.emplace(vk::Buffer::host_visible(device_, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT));
  copied_.clear();
  for (std::size_t i = 0; i < swapchain_->images().size(); ++i) {
    copied_.push_back(std::make_unique<vk::Semaphore>(device_));
  }
}

void Presenter::recreate(VkExtent2D wanted) {
  device_.wait_idle();
  auto next = std::make_unique<vk::Swapchain>(device_, surface_, swapchain_desc(wanted), swapchain_.get());
  swapchain_ = std::move(next);
  make_buffers();
}

bool Presenter::present(const render::Rgb8Image& frame, render::Rgb8Image* read_back) {
  const VkExtent2D e = swapchain_->extent();
  if (frame.width != e.width || frame.height != e.height) {
    throw vk::Error("Presenter: the frame is not the swapchain's size");
  }
  if (read_back && !readback_) {
    throw vk::UnsupportedError("Presenter: this surface does not allow reading swapchain images");
  }

  // The previous copy must be done before `acquired_` is signalled again (its wait has then executed) and before
  // the staging buffer is rewritten.
  done_.wait();
  const vk::Swapchain::Acquired acquired = swapchain_->acquire(acquired_.handle());
  if (!acquired.index) return false;  // out of date: nothing was signalled, nothing to undo
  const uint32_t index = *acquired.index;
  const VkImage image = swapchain_->images()[index];
  done_.reset();
  // Pack RGB into the swapchain's byte order, alpha opaque.
  std::vector<uint8_t> texels(std::size_t{e.width} * e.height * kTexelBytes);
  const bool bgra = is_bgra(swapchain_->format());
  for (std::size_t p = 0, n = std::size_t{e.width} * e.height; p < n; ++p) {
    const uint8_t* rgb = &frame.rgb[p * 3];
    uint8_t* out = &texels[p * kTexelBytes];
    out[0] = bgra ? rgb[2] : rgb[0];
    out[1] = rgb[1];
    out[2] = bgra ? rgb[0] : rgb[2];
    out[3] = 255;
  }
  staging_->write_bytes(texels.data(), texels.size());

  pool_.reset();
  vk::begin(cb_);
  // The acquire semaphore is waited on at TRANSFER, so the layout change may start there.
  vk::barrier::color_image(cb_, image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           VK_PIPELINE_STAGE_TRANSFER_BIT, 0, VK_PIPELINE_STAGE_TRANSFER_BIT,
                           VK_ACCESS_TRANSFER_WRITE_BIT);
  vk::copy_buffer_to_color_image(cb_, *staging_, image, e, kTexelBytes);
  VkImageLayout layout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
  if (read_back) {
    vk::barrier::color_image(cb_, image, layout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT,
                             VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT);
    layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    vk::copy_color_image_to_buffer(cb_, image, e, kTexelBytes, layout, *readback_);
  }
  // Presentation needs no access mask: the semaphore signalled after this batch orders it.
  vk::barrier::color_image(cb_, image, layout, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_PIPELINE_STAGE_TRANSFER_BIT,
                           read_back ? VkAccessFlags{0} : VkAccessFlags{VK_ACCESS_TRANSFER_WRITE_BIT},
                           VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, 0);
  vk::end(cb_);

  const VkSemaphore wait = acquired_.handle();
  const VkPipelineStageFlags wait_stage = VK_PIPELINE_STAGE_TRANSFER_BIT;
  const VkSemaphore signal = copied_[index]->handle();
  VkSubmitInfo submit{};
  submit.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
  submit.waitSemaphoreCount = 1;
  submit.pWaitSemaphores = &wait;
  submit.pWaitDstStageMask = &wait_stage;
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cb_;
  submit.signalSemaphoreCount = 1;
  submit.pSignalSemaphores = &signal;
  vk::check(vkQueueSubmit(device_.queue(), 1, &submit, done_.handle()), "vkQueueSubmit");

  const vk::SwapchainStatus status = swapchain_->present(index, signal);

  if (read_back) {
    done_.wait();
    std::vector<uint8_t> back(texels.size());
    readback_->read_bytes(back.data(), back.size());
    read_back->width = e.width;
    read_back->height = e.height;
    read_back->rgb.resize(std::size_t{e.width} * e.height * 3);
    for (std::size_t p = 0, n = std::size_t{e.width} * e.height; p < n; ++p) {
      const uint8_t* in = &back[p * kTexelBytes];
      read_back->rgb[p * 3 + 0] = bgra ? in[2] : in[0];
      read_back->rgb[p * 3 + 1] = in[1];
      read_back->rgb[p * 3 + 2] = bgra ? in[0] : in[2];
    }
  }
  return status == vk::SwapchainStatus::ok && acquired.status == vk::SwapchainStatus::ok;
}

}  // namespace fcomb::view
