#include "fcomb/vk/render_pass.hpp"

#include "fcomb/vk/error.hpp"

#include <string>

namespace fcomb::vk {

RenderPass::RenderPass(const Device& device, const RenderPassDesc& desc) : desc_(desc) {
  std::vector<VkAttachmentDescription> attachments;
  VkAttachmentDescription color{};
  color.format = desc.color_format;
  color.samples = desc.samples;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  color.storeOp = resolves() ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE;
  color.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  color.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  color.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;  // cleared anyway: no transition cost for old contents
  color.finalLayout = resolves() ? VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL : desc.color_final_layout;
  attachments.push_back(color);

  VkAttachmentReference color_ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkAttachmentReference depth_ref{VK_ATTACHMENT_UNUSED, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
  VkAttachmentReference resolve_ref{VK_ATTACHMENT_UNUSED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  if (has_depth()) {
    VkAttachmentDescription depth{};
    depth.format = desc.depth_format;
    depth.samples = desc.samples;
    depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    depth.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;  // harmless for depth-only formats, required for D24S8
    depth.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    depth.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    depth.finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
    depth_ref.attachment = static_cast<uint32_t>(attachments.size());
    attachments.push_back(depth);
  }
  if (resolves()) {
    VkAttachmentDescription resolve{};
    resolve.format = desc.color_format;
    resolve.samples = VK_SAMPLE_COUNT_1_BIT;
    resolve.loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;  // every texel is written by the resolve
    resolve.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    resolve.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    resolve.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    resolve.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    resolve.finalLayout = desc.color_final_layout;
    resolve_ref.attachment = static_cast<uint32_t>(attachments.size());
    attachments.push_back(resolve);
  }

  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 1;
  subpass.pColorAttachments = &color_ref;
  subpass.pResolveAttachments = resolves() ? &resolve_ref : nullptr;
  subpass.pDepthStencilAttachment = has_depth() ? &depth_ref : nullptr;

  // In: earlier submissions may still read the result image (a previous frame's copy) or use the depth buffer;
  // out: the colour result (written by attachment writes or the resolve) must be visible to the copy.
  std::array<VkSubpassDependency, 2> deps{};
  deps[0].srcSubpass = VK_SUBPASS_EXTERNAL;
  deps[0].dstSubpass = 0;
  deps[0].srcStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT |
                         VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  deps[0].srcAccessMask = VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  deps[0].dstStageMask = VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT |
                         VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  deps[0].dstAccessMask = VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT |
                          VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_COLOR_ATTACHMENT_READ_BIT;
  deps[1].srcSubpass = 0;
  deps[1].dstSubpass = VK_SUBPASS_EXTERNAL;
  deps[1].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  deps[1].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  deps[1].dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
  deps[1].dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;

  VkRenderPassCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO;
  info.attachmentCount = static_cast<uint32_t>(attachments.size());
  info.pAttachments = attachments.data();
  info.subpassCount = 1;
  info.pSubpasses = &subpass;
  info.dependencyCount = static_cast<uint32_t>(deps.size());
  info.pDependencies = deps.data();
  VkRenderPass pass = VK_NULL_HANDLE;
  check(vkCreateRenderPass(device.handle(), &info, nullptr, &pass), "vkCreateRenderPass");
  pass_ = make_device_handle<VkRenderPass, vkDestroyRenderPass>(device.handle(), pass);
}

void RenderPass::begin(VkCommandBuffer cb, VkFramebuffer framebuffer, VkExtent2D extent,
                       const std::array<float, 4>& color, float depth) const {
  std::array<VkClearValue, 3> clears{};
  clears[0].color = {{color[0], color[1], color[2], color[3]}};
  clears[1].depthStencil = {depth, 0};
  // The resolve attachment is not cleared (DONT_CARE), but its slot must exist when it is listed.
  clears[2].color = clears[0].color;
  VkRenderPassBeginInfo info{};
  info.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
  info.renderPass = handle();
  info.framebuffer = framebuffer;
  info.renderArea = {{0, 0}, extent};
  info.clearValueCount = attachment_count();
  info.pClearValues = clears.data();
  if (!has_depth() && resolves()) {
    clears[1] = clears[0];  // colour, resolve
  }
  vkCmdBeginRenderPass(cb, &info, VK_SUBPASS_CONTENTS_INLINE);
}

Framebuffer::Framebuffer(const Device& device, const RenderPass& pass, const std::vector<const Image*>& attachments) {
  if (attachments.size() != pass.attachment_count() || attachments.empty()) {
    throw Error("Framebuffer: render pass takes " + std::to_string(pass.attachment_count()) + " attachments, got " +
                std::to_string(attachments.size()));
  }
  extent_ = attachments.front()->extent();
  std::vector<VkImageView> views;
  for (const Image* image : attachments) {
    if (image->extent().width != extent_.width || image->extent().height != extent_.height) {
      throw Error("Framebuffer: attachments differ in size");
    }
    views.push_back(image->view());
  }
  VkFramebufferCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO;
  info.renderPass = pass.handle();
  info.attachmentCount = static_cast<uint32_t>(views.size());
  info.pAttachments = views.data();
  info.width = extent_.width;
  info.height = extent_.height;
  info.layers = 1;
  VkFramebuffer framebuffer = VK_NULL_HANDLE;
  check(vkCreateFramebuffer(device.handle(), &info, nullptr, &framebuffer), "vkCreateFramebuffer");
  framebuffer_ = make_device_handle<VkFramebuffer, vkDestroyFramebuffer>(device.handle(), framebuffer);
}

}  // namespace fcomb::vk
