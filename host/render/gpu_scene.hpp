// The scene's geometry on the device: one interleaved vertex buffer (position, normal, two uv sets, colour,
// tangent; defaults where the file has none) and one index buffer for
// every primitive, plus the per-instance Draws block. Uploaded once and shared by every model's render.
#pragma once

#include <vector>

#include "fcomb/vk/buffer.hpp"
#include "fcomb/vk/device.hpp"
#include "gpu/gpu_layout.hpp"
#include "scene/scene.hpp"

namespace fcomb::render {

struct Vertex {
  float position[3];
  float normal[3];
  float uv0[2];
  float uv1[2];
  float color[4];    // linear RGBA, 1 without COLOR_0
  float tangent[4];  // xyz, w = bitangent sign; (1, 0, 0, 1) without TANGENT (then unused)
};
static_assert(sizeof(Vertex) == 72);
static_assert(offsetof(Vertex, uv0) == 24 && offsetof(Vertex, color) == 40 && offsetof(Vertex, tangent) == 56);

struct PrimitiveRange {
  uint32_t first_index = 0;
  uint32_t index_count = 0;
  int32_t vertex_offset = 0;  // vkCmdDrawIndexed's base vertex: indices stay primitive-local
};

class GpuScene {
 public:
  // Throws InputError when the geometry exceeds 32-bit draw parameters (2^31 vertices, 2^32 indices).
  GpuScene(const vk::Device& device, const Scene& scene);

  const vk::Buffer& vertices() const { return vertices_; }
  const vk::Buffer& indices() const { return indices_; }
  const vk::Buffer& draws() const { return draws_; }
  const std::vector<PrimitiveRange>& ranges() const { return ranges_; }
  const std::vector<float>& facing() const { return facing_; }  // per instance: +1, or -1 when mirrored
  std::size_t triangle_count() const { return triangles_; }

 private:
  std::vector<PrimitiveRange> ranges_;
  std::vector<float> facing_;
  std::size_t triangles_ = 0;
  vk::Buffer vertices_;
  vk::Buffer indices_;
  vk::Buffer draws_;
};

// The Draws entry of one instance: world matrix and the inverse-transpose of its 3x3 (computed in double).
gpu_layout::Draw make_draw(const glm::dmat4& world);

}  // namespace fcomb::render
