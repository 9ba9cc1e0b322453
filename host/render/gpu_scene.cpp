#include "render/gpu_scene.hpp"

#include <limits>

#include <fmt/format.h>

#include "scene/input_error.hpp"

namespace fcomb::render {
namespace {

template <typename T>
vk::Buffer upload(const vk::Device& device, const std::vector<T>& data, VkBufferUsageFlags usage) {
  vk::Buffer b = vk::Buffer::device_local(device, std::max<VkDeviceSize>(data.size() * sizeof(T), 16), usage);
  b.upload(device, data);
  return b;
}

}  // namespace

gpu_layout::Draw make_draw(const glm::dmat4& world) {
  gpu_layout::Draw d{};
  const glm::dmat3 normal = glm::transpose(glm::inverse(glm::dmat3(world)));
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      d.world[c * 4 + r] = static_cast<float>(world[c][r]);
      d.normal[c * 4 + r] = (c < 3 && r < 3) ? static_cast<float>(normal[c][r]) : (c == r ? 1.0f : 0.0f);
    }
  }
  return d;
}

GpuScene::GpuScene(const vk::Device& device, const Scene& scene)
    : vertices_([&] {
        std::vector<Vertex> v;
        std::size_t total_indices = 0;
        for (const MeshPrimitive& p : scene.primitives) {
          if (v.size() + p.positions.size() > static_cast<std::size_t>(std::numeric_limits<int32_t>::max()) ||
              total_indices + p.indices.size() > std::numeric_limits<uint32_t>::max()) {
            throw InputError("the scene's geometry exceeds 2^31 vertices or 2^32 indices");
          }
          ranges_.push_back({static_cast<uint32_t>(total_indices), static_cast<uint32_t>(p.indices.size()),
                             static_cast<int32_t>(v.size())});
          total_indices += p.indices.size();
          triangles_ += p.indices.size() / 3;
          for (std::size_t i = 0; i < p.positions.size(); ++i) {
            Vertex x{{p.positions[i].x, p.positions[i].y, p.positions[i].z},
                     {p.normals[i].x, p.normals[i].y, p.normals[i].z},
                     {0.0f, 0.0f},
                     {0.0f, 0.0f},
                     {1.0f, 1.0f, 1.0f, 1.0f},
                     {1.0f, 0.0f, 0.0f, 1.0f}};
            for (int set = 0; set < 2; ++set) {
              if (p.texcoords[set].empty()) continue;
              float* uv = set == 0 ? x.uv0 : x.uv1;
              uv[0] = p.texcoords[set][i].x;
              uv[1] = p.texcoords[set][i].y;
            }
            if (!p.colors.empty()) {
              for (int c = 0; c < 4; ++c) x.color[c] = p.colors[i][c];
            }
            if (!p.tangents.empty()) {
              for (int c = 0; c < 4; ++c) x.tangent[c] = p.tangents[i][c];
            }
            v.push_back(x);
          }
        }
        return upload(device, v, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
      }()),
      indices_([&] {
        std::vector<uint32_t> all;
        for (const MeshPrimitive& p : scene.primitives) all.insert(all.end(), p.indices.begin(), p.indices.end());
        return upload(device, all, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
      }()),
      draws_([&] {
        std::vector<gpu_layout::Draw> draws;
        for (const DrawInstance& d : scene.instances) {
          draws.push_back(make_draw(d.world));
          facing_.push_back(glm::determinant(glm::dmat3(d.world)) < 0.0 ? -1.0f : 1.0f);
        }
        return upload(device, draws, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
      }()) {}

}  // namespace fcomb::render
