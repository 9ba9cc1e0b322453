// Offscreen graphics end to end: render pass (1x and MSAA with resolve), depth test, spec constants in a graphics
// pipeline, image readback with tight rows, size and sample-count checks.
#include "vk_test_fixture.hpp"

#include <array>
#include <cmath>
#include <vector>

namespace fcomb::vk::test {
namespace {

constexpr VkFormat kColor = VK_FORMAT_R32G32B32A32_SFLOAT;
constexpr uint32_t kWidth = 30;  // not a multiple of 4: lavapipe pads linear rows, the copy must not
constexpr uint32_t kHeight = 20;

struct Vertex {
  float x, y, z;
};

struct Draw {
  std::vector<Vertex> vertices;  // triangle list
  std::array<float, 4> color;
};

VkFormat depth_format(const Device& device) {
  const std::array<VkFormat, 3> candidates{VK_FORMAT_D32_SFLOAT, VK_FORMAT_D24_UNORM_S8_UINT, VK_FORMAT_D16_UNORM};
  auto f = first_supported_format(device, candidates, VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT);
  if (!f) throw Error("no depth format");
  return *f;
}

// Renders the draws in order and returns RGBA float pixels, row-major, top row first.
std::vector<float> render(const Device& device, VkSampleCountFlagBits samples, const std::vector<Draw>& draws,
                          float spec_scale = 1.0f) {
  RenderPassDesc pass_desc;
  pass_desc.color_format = kColor;
  pass_desc.depth_format = depth_format(device);
  pass_desc.samples = samples;
  RenderPass pass(device, pass_desc);

  const VkImageUsageFlags result_usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  Image color(device,
              {kColor, kWidth, kHeight,
               samples == VK_SAMPLE_COUNT_1_BIT ? result_usage : VkImageUsageFlags{VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT},
               samples});
  Image depth(device, {pass_desc.depth_format, kWidth, kHeight, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, samples,
                       VK_IMAGE_ASPECT_DEPTH_BIT});
  std::optional<Image> resolve;
  std::vector<const Image*> attachments{&color, &depth};
  if (samples != VK_SAMPLE_COUNT_1_BIT) {
    resolve.emplace(device, ImageDesc{kColor, kWidth, kHeight, result_usage});
    attachments.push_back(&*resolve);
  }
  Framebuffer framebuffer(device, pass, attachments);

  PipelineLayoutDesc layout_desc;
  layout_desc.push_constant_size = 16;
  layout_desc.push_constant_stages = VK_SHADER_STAGE_FRAGMENT_BIT;
  layout_desc.max_sets = 0;
  PipelineLayout layout(device, layout_desc);
  ShaderModule vs(device, std::filesystem::path(spirv_path("flat.vert.spv")));
  ShaderModule fs(device, std::filesystem::path(spirv_path("flat.frag.spv")));
  GraphicsPipelineDesc desc;
  desc.vertex_bindings = {{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX}};
  desc.vertex_attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0}};
  desc.spec.add(0, spec_scale);
  GraphicsPipeline pipeline(device, layout, pass, vs, fs, desc);

  std::vector<Vertex> all;
  for (const Draw& d : draws) all.insert(all.end(), d.vertices.begin(), d.vertices.end());
  Buffer vertices = Buffer::host_visible(device, all.size() * sizeof(Vertex), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
  vertices.write(all);
  const Image& result = resolve ? *resolve : color;
  Buffer readback = Buffer::host_visible(device, VkDeviceSize{kWidth} * kHeight * 16, VK_BUFFER_USAGE_TRANSFER_DST_BIT);

  device.submit_and_wait([&](VkCommandBuffer cb) {
    pass.begin(cb, framebuffer.handle(), framebuffer.extent(), {0.0f, 0.0f, 0.0f, 0.0f});
    pipeline.bind(cb);
    GraphicsPipeline::set_viewport(cb, framebuffer.extent());
    const VkDeviceSize offset = 0;
    const VkBuffer vb = vertices.handle();
    vkCmdBindVertexBuffers(cb, 0, 1, &vb, &offset);
    uint32_t first = 0;
    for (const Draw& d : draws) {
      layout.push(cb, d.color);
      vkCmdDraw(cb, static_cast<uint32_t>(d.vertices.size()), 1, first, 0);
      first += static_cast<uint32_t>(d.vertices.size());
    }
    RenderPass::end(cb);
    copy_image_to_buffer(cb, result, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback);
  });
  return readback.read<float>();
}

const float* pixel(const std::vector<float>& img, uint32_t x, uint32_t y) { return &img[(y * kWidth + x) * 4]; }

// Lower-left half of the viewport (Vulkan clip y points down, so y = +1 is the bottom row).
Draw lower_left(float z, std::array<float, 4> color) {
  return {{{-1.0f, -1.0f, z}, {-1.0f, 1.0f, z}, {1.0f, 1.0f, z}}, color};
}
Draw full_screen(float z, std::array<float, 4> color) {
  return {{{-1.0f, -1.0f, z}, {-1.0f, 3.0f, z}, {3.0f, -1.0f, z}}, color};
}

class GraphicsTest : public VkTest {};

TEST_F(GraphicsTest, SingleSampleTriangleCoversItsHalf) {
  const auto img = render(*device, VK_SAMPLE_COUNT_1_BIT, {lower_left(0.5f, {1.0f, 0.5f, 0.25f, 1.0f})});
  ASSERT_EQ(img.size(), std::size_t{kWidth} * kHeight * 4);
  EXPECT_EQ(pixel(img, 0, kHeight - 1)[0], 1.0f);  // bottom-left: inside
  EXPECT_EQ(pixel(img, 0, kHeight - 1)[2], 0.25f);
  EXPECT_EQ(pixel(img, kWidth - 1, 0)[3], 0.0f);  // top-right: cleared
  // Every pixel is exactly the colour or the clear value at 1x.
  for (std::size_t i = 0; i < img.size(); i += 4) {
    EXPECT_TRUE(img[i + 3] == 0.0f || img[i + 3] == 1.0f) << "pixel " << i / 4;
  }
}

TEST_F(GraphicsTest, SpecConstantReachesTheFragmentShader) {
  const auto img = render(*device, VK_SAMPLE_COUNT_1_BIT, {full_screen(0.5f, {0.25f, 0.25f, 0.25f, 0.25f})}, 2.0f);
  EXPECT_EQ(pixel(img, 5, 5)[0], 0.5f);
}

TEST_F(GraphicsTest, DepthTestKeepsTheNearerSurface) {
  // Far drawn last must lose against near drawn first.
  const auto img = render(*device, VK_SAMPLE_COUNT_1_BIT,
                          {full_screen(0.25f, {0.0f, 1.0f, 0.0f, 1.0f}), full_screen(0.75f, {1.0f, 0.0f, 0.0f, 1.0f})});
  EXPECT_EQ(pixel(img, 10, 10)[1], 1.0f);
  EXPECT_EQ(pixel(img, 10, 10)[0], 0.0f);
}

TEST_F(GraphicsTest, MultisampleResolveAveragesEdgeCoverage) {
  const VkSampleCountFlags counts = device->limits().framebufferColorSampleCounts &
                                    device->limits().framebufferDepthSampleCounts &
                                    supported_sample_counts(*device, kColor, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT);
  if (!(counts & VK_SAMPLE_COUNT_4_BIT)) GTEST_SKIP() << "no 4x MSAA";
  const auto img = render(*device, VK_SAMPLE_COUNT_4_BIT, {lower_left(0.5f, {1.0f, 1.0f, 1.0f, 1.0f})});
  bool partial = false;
  for (std::size_t i = 0; i < img.size(); i += 4) {
    const float a = img[i + 3];
    EXPECT_TRUE(a == 0.0f || a == 0.25f || a == 0.5f || a == 0.75f || a == 1.0f) << a;
    partial = partial || (a > 0.0f && a < 1.0f);
  }
  EXPECT_TRUE(partial) << "the diagonal edge should have partially covered pixels";
  EXPECT_EQ(pixel(img, 0, kHeight - 1)[3], 1.0f);
  EXPECT_EQ(pixel(img, kWidth - 1, 0)[3], 0.0f);
}

TEST_F(GraphicsTest, ImageLargerThanTheLimitIsRejected) {
  const uint32_t too_big = device->limits().maxImageDimension2D + 1;
  EXPECT_THROW(Image(*device, ImageDesc{kColor, too_big, 4, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT}), Error);
  EXPECT_THROW(Image(*device, ImageDesc{kColor, 0, 4, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT}), Error);
}

TEST_F(GraphicsTest, UnsupportedSampleCountIsRejected) {
  const VkSampleCountFlags counts = supported_sample_counts(*device, kColor, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT);
  if (counts & VK_SAMPLE_COUNT_64_BIT) GTEST_SKIP() << "device supports 64x";
  EXPECT_THROW(Image(*device, ImageDesc{kColor, 8, 8, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, VK_SAMPLE_COUNT_64_BIT}),
               Error);
}

TEST_F(GraphicsTest, TexelSizes) {
  EXPECT_EQ(texel_size(VK_FORMAT_R32G32B32A32_SFLOAT), 16u);
  EXPECT_EQ(texel_size(VK_FORMAT_R8G8B8A8_UNORM), 4u);
  EXPECT_THROW(texel_size(VK_FORMAT_BC1_RGB_UNORM_BLOCK), Error);
}

}  // namespace
}  // namespace fcomb::vk::test
