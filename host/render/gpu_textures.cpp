#include "render/gpu_textures.hpp"

#include <utility>
#include <vector>

#include <fmt/format.h>

#include "fcomb/vk/buffer.hpp"
#include "scene/input_error.hpp"
#include "scene/texture_mips.hpp"

namespace fcomb::render {
namespace {

constexpr VkFormatFeatureFlags kSampledFeatures = VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT |
                                                  VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT |
                                                  VK_FORMAT_FEATURE_TRANSFER_DST_BIT;

VkSamplerAddressMode address(int wrap) {
  switch (wrap) {
    case 33071: return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    case 33648: return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
    default: return VK_SAMPLER_ADDRESS_MODE_REPEAT;  // 10497, and the default
  }
}

// Uploads `chain` into a new image of `format` and leaves it in SHADER_READ_ONLY_OPTIMAL. The chain's bytes are
// freed once they are in the staging buffer, before the copy: at most two copies of a texture (staging and image)
// exist beside the scene's decoded pixels, not three (docs/rendering.md, the memory a budget pixel costs).
std::unique_ptr<vk::Image> upload(const vk::Device& device, VkFormat format, uint32_t width, uint32_t height,
                                  MipChain chain) {
  auto image = std::make_unique<vk::Image>(
      device, vk::ImageDesc{format, width, height, VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                            VK_SAMPLE_COUNT_1_BIT, VK_IMAGE_ASPECT_COLOR_BIT, chain.levels});
  vk::Buffer staging = vk::Buffer::host_visible(device, chain.bytes.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
  staging.write_bytes(chain.bytes.data(), chain.bytes.size());
  std::vector<uint8_t>().swap(chain.bytes);
  std::vector<VkDeviceSize> offsets(chain.offsets.begin(), chain.offsets.end());
  device.submit_and_wait([&](VkCommandBuffer cb) {
    vk::barrier::image(cb, *image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                       VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0, VK_PIPELINE_STAGE_TRANSFER_BIT,
                       VK_ACCESS_TRANSFER_WRITE_BIT);
    vk::copy_buffer_to_mips(cb, staging, *image, offsets);
    vk::barrier::image(cb, *image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                       VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                       VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT);
  });
  return image;
}

}  // namespace

vk::SamplerDesc sampler_desc(const Sampler& s) {
  vk::SamplerDesc d;
  d.mag_filter = s.mag_filter == 9728 ? VK_FILTER_NEAREST : VK_FILTER_LINEAR;
  switch (s.min_filter) {
    case 9728:  // NEAREST: level 0 only (maxLod 0.25 with nearest mip selection rounds every LOD to level 0)
      d.min_filter = VK_FILTER_NEAREST;
      d.mipmap_mode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
      d.max_lod = 0.25f;
      break;
    case 9729:  // LINEAR: level 0 only
      d.min_filter = VK_FILTER_LINEAR;
      d.mipmap_mode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
      d.max_lod = 0.25f;
      break;
    case 9984:  // NEAREST_MIPMAP_NEAREST
      d.min_filter = VK_FILTER_NEAREST;
      d.mipmap_mode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
      break;
    case 9985:  // LINEAR_MIPMAP_NEAREST
      d.min_filter = VK_FILTER_LINEAR;
      d.mipmap_mode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
      break;
    case 9986:  // NEAREST_MIPMAP_LINEAR
      d.min_filter = VK_FILTER_NEAREST;
      d.mipmap_mode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
      break;
    default:  // 9987 LINEAR_MIPMAP_LINEAR, and undefined
      d.min_filter = VK_FILTER_LINEAR;
      d.mipmap_mode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
      break;
  }
  d.address_u = address(s.wrap_s);
  d.address_v = address(s.wrap_t);
  return d;
}

GpuTextures::GpuTextures(const vk::Device& device, const Scene& scene) : device_(device), scene_(scene) {
  // Textured materials need their images; alpha masks and vertex colours go through the textured shader too, with
  // the white image in every slot.
  bool any = false;
  for (const Material& m : scene.materials) any = any || m.has_textures() || m.alpha_mode == AlphaMode::mask;
  for (const MeshPrimitive& p : scene.primitives) any = any || !p.colors.empty();
  per_material_.resize(scene.materials.size());
  if (!any) return;
  for (VkFormat f : {VK_FORMAT_R8G8B8A8_SRGB, VK_FORMAT_R8G8B8A8_UNORM}) {
    if (!vk::supports_optimal_features(device, f, kSampledFeatures)) {
      throw InputError(fmt::format("device '{}' cannot sample RGBA8 {} textures with linear filtering",
                                   device.info().name, f == VK_FORMAT_R8G8B8A8_SRGB ? "sRGB" : "UNORM"));
    }
  }
  for (const Sampler& s : scene.samplers) samplers_.push_back(std::make_unique<vk::Sampler>(device, sampler_desc(s)));
  TextureImage white{"white", 1, 1, {255, 255, 255, 255}, {}};
  white_ = upload(device, VK_FORMAT_R8G8B8A8_UNORM, 1, 1, make_mip_chain(white, false));
  white_sampler_ = std::make_unique<vk::Sampler>(device, vk::SamplerDesc{});
  // Every image a material uses, in the colour space of its slot, uploaded now (not on first draw).
  for (std::size_t i = 0; i < scene.materials.size(); ++i) per_material_[i] = resolve(scene.materials[i]);
}

const vk::Image& GpuTextures::image(uint32_t scene_image, bool srgb) {
  auto& slot = images_[{scene_image, srgb}];
  if (!slot) {
    const TextureImage& img = scene_.images[scene_image];
    // A 16-bit image in a linear slot keeps its 16 bits where the device filters R16G16B16A16_UNORM (Vulkan
    // requires it for sampled images, not for linear filtering); the sRGB slots have no 16-bit format.
    const bool wide = !srgb && !img.rgba16.empty() &&
                      vk::supports_optimal_features(device_, VK_FORMAT_R16G16B16A16_UNORM, kSampledFeatures);
    MipChain chain = wide ? make_mip_chain16(img) : make_mip_chain(img, srgb);
    const VkFormat format =
        wide ? VK_FORMAT_R16G16B16A16_UNORM : (srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM);
    bytes_ += chain.bytes.size();
    slot = upload(device_, format, img.width, img.height, std::move(chain));
  }
  return *slot;
}

std::array<vk::SampledImage, kTextureSlots> GpuTextures::resolve(const Material& m) {
  std::array<vk::SampledImage, kTextureSlots> out;
  const std::optional<TextureRef>* refs[kTextureSlots] = {&m.base_color_texture, &m.metallic_roughness_texture,
                                                          &m.normal_texture, &m.emissive_texture, &m.occlusion_texture};
  for (uint32_t s = 0; s < kTextureSlots; ++s) {
    if (!*refs[s]) {
      out[s] = {white_->view(), white_sampler_->handle()};
      continue;
    }
    const Texture& t = scene_.textures[(*refs[s])->texture];
    const bool srgb =
        s == static_cast<uint32_t>(TextureSlot::base_color) || s == static_cast<uint32_t>(TextureSlot::emissive);
    const vk::Image& img = image(t.image, srgb);
    out[s] = {img.view(), samplers_[t.sampler]->handle()};
  }
  return out;
}

}  // namespace fcomb::render
