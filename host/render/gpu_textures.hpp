// The scene's textures on the device: one sampled image (with its host-generated mip chain) per (glTF image, colour
// space) the materials use -- sRGB for baseColor and emissive, UNORM for the others -- one VkSampler per distinct
// glTF sampler, and a 1x1 white image for the slots a textured material leaves empty. Nothing is made for a scene
// whose draws all use shade.frag (no textures, alpha masks or vertex colours).
#pragma once

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "fcomb/vk/device.hpp"
#include "fcomb/vk/image.hpp"
#include "fcomb/vk/pipeline_layout.hpp"
#include "fcomb/vk/sampler.hpp"
#include "gpu/gpu_layout.hpp"
#include "scene/scene.hpp"

namespace fcomb::render {

// Binding order of the texture set (set 1) in shade_textured.frag.
enum class TextureSlot : uint32_t { base_color = 0, metallic_roughness, normal, emissive, occlusion };
using gpu_layout::kTextureSlots;

// The Vulkan sampler state for a glTF sampler (undefined filters: trilinear, what engines default to).
vk::SamplerDesc sampler_desc(const Sampler& s);

class GpuTextures {
 public:
  // Throws InputError when the device cannot sample RGBA8 sRGB/UNORM images with linear filtering.
  GpuTextures(const vk::Device& device, const Scene& scene);

  // The five slots of scene material `material`, unused slots filled with the white image (all white for a
  // material without textures, which the renderer draws without a texture set).
  const std::array<vk::SampledImage, kTextureSlots>& material_images(uint32_t material) const {
    return per_material_[material];
  }
  std::size_t image_count() const { return images_.size(); }
  std::size_t sampler_count() const { return samplers_.size(); }
  uint64_t texel_bytes() const { return bytes_; }  // all mip levels of all images

 private:
  const vk::Image& image(uint32_t scene_image, bool srgb);
  std::array<vk::SampledImage, kTextureSlots> resolve(const Material& material);

  const vk::Device& device_;
  const Scene& scene_;
  std::map<std::pair<uint32_t, bool>, std::unique_ptr<vk::Image>> images_;
  std::vector<std::unique_ptr<vk::Sampler>> samplers_;  // per Scene::samplers entry
  std::unique_ptr<vk::Image> white_;
  std::unique_ptr<vk::Sampler> white_sampler_;
  uint64_t bytes_ = 0;
  std::vector<std::array<vk::SampledImage, kTextureSlots>> per_material_;
};

}  // namespace fcomb::render
