// mip_repro: a standalone, headless Vulkan repro (no fcomb code) for issue 23 item 3, "lines along triangle edges
// with mipmapped textures on lavapipe". A 16x16 noise texture with a full mip chain is magnified onto a 12x12-cell
// (288-triangle) plane in a 256x256 R32G32B32A32_SFLOAT target. Each variant renders twice, with a trilinear
// sampler (mipmapMode LINEAR, maxLod VK_LOD_CLAMP_NONE: fcomb's LINEAR_MIPMAP_LINEAR) and a level-0 sampler
// (mipmapMode NEAREST, maxLod 0.25: fcomb's LINEAR); under magnification both must give the same image. It prints
// the max abs difference and the share of pixels differing by > 1/255, one thing varied at a time, then
// textureQueryLod and derivative diagnostics. Rows marked "vs texture(v_uv)" compare two trilinear renders instead
// (for a minified texture: MIP_REPRO_TEX=1024). See README.md for what it shows.
//
// Build:  glslc mip_repro.vert -o OUT/mip_repro.vert.spv; glslc mip_repro.frag -o OUT/mip_repro.frag.spv;
//         glslc -DUV_QUALIFIER=centroid mip_repro.frag -o OUT/mip_repro_centroid.frag.spv;
//         g++ -std=c++20 -O1 -Wall -o OUT/mip_repro mip_repro.cpp -lvulkan
// Run:    VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json OUT/mip_repro OUT [DUMP_DIR]
// Environment: MIP_REPRO_SIZE, MIP_REPRO_TEX, MIP_REPRO_CELLS, MIP_REPRO_EXTENT (geometry), MIP_REPRO_BENCH=N
// (timings), MIP_REPRO_NO_VALIDATION (validation layer off). Exit status 3 if the validation layer said anything.
#include <vulkan/vulkan.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace {

// Defaults; MIP_REPRO_SIZE, MIP_REPRO_TEX, MIP_REPRO_CELLS and MIP_REPRO_EXTENT override them.
uint32_t kSize = 256;  // target width and height
uint32_t kTex = 16;    // texture width and height (a power of two)
uint32_t kLevels = 5;  // log2(kTex) + 1
uint32_t kCells = 12;  // plane grid, two triangles per cell
float kExtent = 0.9f;  // plane half-size in NDC (flat view)
constexpr VkFormat kColor = VK_FORMAT_R32G32B32A32_SFLOAT;

int g_validation_messages = 0;

void check(VkResult r, const char* what) {
  if (r != VK_SUCCESS) {
    std::fprintf(stderr, "%s failed: %d\n", what, static_cast<int>(r));
    std::exit(1);
  }
}

VKAPI_ATTR VkBool32 VKAPI_CALL on_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                          VkDebugUtilsMessageTypeFlagsEXT,
                                          const VkDebugUtilsMessengerCallbackDataEXT* d, void*) {
  if (severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) {
    ++g_validation_messages;
    std::fprintf(stderr, "VALIDATION: %s\n", d->pMessage);
  }
  return VK_FALSE;
}

struct Ctx {
  VkInstance instance = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
  VkPhysicalDevice phys = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  uint32_t family = 0;
  VkCommandPool pool = VK_NULL_HANDLE;
  VkPhysicalDeviceMemoryProperties mem{};
} g;

uint32_t memory_type(uint32_t bits, VkMemoryPropertyFlags want) {
  for (uint32_t i = 0; i < g.mem.memoryTypeCount; ++i) {
    if ((bits & (1u << i)) && (g.mem.memoryTypes[i].propertyFlags & want) == want) return i;
  }
  std::fprintf(stderr, "no memory type\n");
  std::exit(1);
}

struct Buffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  void* map = nullptr;
};

Buffer make_buffer(VkDeviceSize size, VkBufferUsageFlags usage) {
  Buffer b;
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = usage;
  check(vkCreateBuffer(g.device, &info, nullptr, &b.buffer), "vkCreateBuffer");
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(g.device, b.buffer, &req);
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = req.size;
  alloc.memoryTypeIndex =
      memory_type(req.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  check(vkAllocateMemory(g.device, &alloc, nullptr, &b.memory), "vkAllocateMemory");
  check(vkBindBufferMemory(g.device, b.buffer, b.memory, 0), "vkBindBufferMemory");
  check(vkMapMemory(g.device, b.memory, 0, VK_WHOLE_SIZE, 0, &b.map), "vkMapMemory");
  return b;
}

struct Image {
  VkImage image = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
};

Image make_image(VkFormat format, uint32_t w, uint32_t h, uint32_t levels, VkSampleCountFlagBits samples,
                 VkImageUsageFlags usage) {
  Image im;
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = format;
  info.extent = {w, h, 1};
  info.mipLevels = levels;
  info.arrayLayers = 1;
  info.samples = samples;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = usage;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  check(vkCreateImage(g.device, &info, nullptr, &im.image), "vkCreateImage");
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(g.device, im.image, &req);
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = req.size;
  alloc.memoryTypeIndex = memory_type(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  check(vkAllocateMemory(g.device, &alloc, nullptr, &im.memory), "vkAllocateMemory");
  check(vkBindImageMemory(g.device, im.image, im.memory, 0), "vkBindImageMemory");
  VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  view.image = im.image;
  view.viewType = VK_IMAGE_VIEW_TYPE_2D;
  view.format = format;
  view.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, levels, 0, 1};
  check(vkCreateImageView(g.device, &view, nullptr, &im.view), "vkCreateImageView");
  return im;
}

template <class F>
void submit(F&& record) {
  VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc.commandPool = g.pool;
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  VkCommandBuffer cb;
  check(vkAllocateCommandBuffers(g.device, &alloc, &cb), "vkAllocateCommandBuffers");
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  check(vkBeginCommandBuffer(cb, &begin), "vkBeginCommandBuffer");
  record(cb);
  check(vkEndCommandBuffer(cb), "vkEndCommandBuffer");
  VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  si.commandBufferCount = 1;
  si.pCommandBuffers = &cb;
  check(vkQueueSubmit(g.queue, 1, &si, VK_NULL_HANDLE), "vkQueueSubmit");
  check(vkQueueWaitIdle(g.queue), "vkQueueWaitIdle");
  vkFreeCommandBuffers(g.device, g.pool, 1, &cb);
}

void barrier(VkCommandBuffer cb, VkImage image, uint32_t levels, VkImageLayout from, VkImageLayout to,
             VkPipelineStageFlags src_stage, VkAccessFlags src, VkPipelineStageFlags dst_stage, VkAccessFlags dst) {
  VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  b.srcAccessMask = src;
  b.dstAccessMask = dst;
  b.oldLayout = from;
  b.newLayout = to;
  b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image;
  b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, levels, 0, 1};
  vkCmdPipelineBarrier(cb, src_stage, dst_stage, 0, 0, nullptr, 0, nullptr, 1, &b);
}

VkShaderModule load_module(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    std::fprintf(stderr, "cannot read %s\n", path.c_str());
    std::exit(1);
  }
  std::vector<char> bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = bytes.size();
  info.pCode = reinterpret_cast<const uint32_t*>(bytes.data());
  VkShaderModule m;
  check(vkCreateShaderModule(g.device, &info, nullptr, &m), "vkCreateShaderModule");
  return m;
}

// Column-major 4x4 (GLSL's layout).
struct Mat4 {
  float m[16]{};
};
Mat4 mul(const Mat4& a, const Mat4& b) {
  Mat4 r;
  for (int c = 0; c < 4; ++c)
    for (int rr = 0; rr < 4; ++rr) {
      float s = 0;
      for (int k = 0; k < 4; ++k) s += a.m[k * 4 + rr] * b.m[c * 4 + k];
      r.m[c * 4 + rr] = s;
    }
  return r;
}
Mat4 identity() {
  Mat4 r;
  r.m[0] = r.m[5] = r.m[10] = r.m[15] = 1;
  return r;
}
// The plane (xy in [-1, 1]) tilted 50 degrees about x, 2.6 in front of a 45-degree perspective camera
// (Vulkan clip space: y down, depth 0..1).
Mat4 perspective_view() {
  const float a = 50.0f * 3.14159265f / 180.0f;
  Mat4 rot = identity();
  rot.m[5] = std::cos(a);
  rot.m[6] = std::sin(a);
  rot.m[9] = -std::sin(a);
  rot.m[10] = std::cos(a);
  Mat4 tr = identity();
  tr.m[14] = -2.6f;
  const float f = 1.0f / std::tan(22.5f * 3.14159265f / 180.0f), n = 0.1f, fa = 10.0f;
  Mat4 p;
  p.m[0] = f;
  p.m[5] = -f;
  p.m[10] = fa / (n - fa);
  p.m[11] = -1;
  p.m[14] = n * fa / (n - fa);
  return mul(p, mul(tr, rot));
}
Mat4 flat_view() {
  Mat4 r = identity();
  r.m[0] = r.m[5] = kExtent;
  r.m[14] = 0.5f;  // z = 0.5
  return r;
}

struct Push {
  Mat4 mvp;
  float row0[4];
  float row1[4];
  uint32_t index[4];
};

// The uv transforms (fcomb's RenderUvTransform: two rows, row0.w > 0.5 selects TEXCOORD_1). Transform 0: identity on
// TEXCOORD_0; transform 1: TEXCOORD_1 (= TEXCOORD_0 / 2 in the vertex shader) scaled by 2. Both give the same uv.
const float kTransforms[2][8] = {{1, 0, 0, 0, 0, 1, 0, 0}, {2, 0, 0, 1, 0, 2, 0, 0}};

struct Variant {
  const char* name;
  VkSampleCountFlagBits samples;
  bool sample_shading;
  float min_sample_shading;
  bool centroid;
  int mode;
  bool perspective;
  uint32_t index = 0;  // which uv transform
  int ref_mode = -1;   // -1: compare with the level-0 sampler; else with this mode's trilinear render
};

struct Target {
  VkSampleCountFlagBits samples;
  Image msaa;    // samples > 1 only
  Image result;  // single-sample result (resolve target)
  VkRenderPass pass = VK_NULL_HANDLE;
  VkFramebuffer framebuffer = VK_NULL_HANDLE;
};

Target make_target(VkSampleCountFlagBits samples) {
  Target t;
  t.samples = samples;
  const bool ms = samples != VK_SAMPLE_COUNT_1_BIT;
  t.result = make_image(kColor, kSize, kSize, 1, VK_SAMPLE_COUNT_1_BIT,
                        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
  if (ms) t.msaa = make_image(kColor, kSize, kSize, 1, samples, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT);
  std::array<VkAttachmentDescription, 2> att{};
  att[0].format = kColor;
  att[0].samples = samples;
  att[0].loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  att[0].storeOp = ms ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE;
  att[0].stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  att[0].stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  att[0].initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  att[0].finalLayout = ms ? VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL : VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  att[1] = att[0];
  att[1].samples = VK_SAMPLE_COUNT_1_BIT;
  att[1].loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  att[1].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  att[1].finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  VkAttachmentReference color{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkAttachmentReference resolve{1, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkSubpassDescription sub{};
  sub.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  sub.colorAttachmentCount = 1;
  sub.pColorAttachments = &color;
  sub.pResolveAttachments = ms ? &resolve : nullptr;
  VkSubpassDependency dep{};
  dep.srcSubpass = 0;
  dep.dstSubpass = VK_SUBPASS_EXTERNAL;
  dep.srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  dep.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  dep.dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
  dep.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
  VkRenderPassCreateInfo rp{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  rp.attachmentCount = ms ? 2 : 1;
  rp.pAttachments = att.data();
  rp.subpassCount = 1;
  rp.pSubpasses = &sub;
  rp.dependencyCount = 1;
  rp.pDependencies = &dep;
  check(vkCreateRenderPass(g.device, &rp, nullptr, &t.pass), "vkCreateRenderPass");
  std::array<VkImageView, 2> views{ms ? t.msaa.view : t.result.view, t.result.view};
  VkFramebufferCreateInfo fb{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
  fb.renderPass = t.pass;
  fb.attachmentCount = rp.attachmentCount;
  fb.pAttachments = views.data();
  fb.width = kSize;
  fb.height = kSize;
  fb.layers = 1;
  check(vkCreateFramebuffer(g.device, &fb, nullptr, &t.framebuffer), "vkCreateFramebuffer");
  return t;
}

struct Scene {
  VkShaderModule vert, frag, frag_centroid;
  VkDescriptorSetLayout set_layout;
  VkPipelineLayout layout;
  VkDescriptorSet sets[2];  // 0: trilinear sampler, 1: level-0 sampler
  Buffer vertices, indices;
  uint32_t index_count = 0;
  Buffer readback;
  Target targets[2];  // 1 and 4 samples
} s;

VkPipeline make_pipeline(const Variant& v, const Target& t) {
  VkSpecializationMapEntry entry{0, 0, sizeof(int)};
  VkSpecializationInfo spec{1, &entry, sizeof(int), &v.mode};
  std::array<VkPipelineShaderStageCreateInfo, 2> stages{};
  stages[0].sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
  stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
  stages[0].module = s.vert;
  stages[0].pName = "main";
  stages[1] = stages[0];
  stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
  stages[1].module = v.centroid ? s.frag_centroid : s.frag;
  stages[1].pSpecializationInfo = &spec;
  VkVertexInputBindingDescription binding{0, 5 * sizeof(float), VK_VERTEX_INPUT_RATE_VERTEX};
  std::array<VkVertexInputAttributeDescription, 2> attrs{
      {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0}, {1, 0, VK_FORMAT_R32G32_SFLOAT, 3 * sizeof(float)}}};
  VkPipelineVertexInputStateCreateInfo vi{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  vi.vertexBindingDescriptionCount = 1;
  vi.pVertexBindingDescriptions = &binding;
  vi.vertexAttributeDescriptionCount = 2;
  vi.pVertexAttributeDescriptions = attrs.data();
  VkPipelineInputAssemblyStateCreateInfo ia{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  ia.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkViewport viewport{0, 0, float(kSize), float(kSize), 0, 1};
  VkRect2D scissor{{0, 0}, {kSize, kSize}};
  VkPipelineViewportStateCreateInfo vp{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  vp.viewportCount = 1;
  vp.pViewports = &viewport;
  vp.scissorCount = 1;
  vp.pScissors = &scissor;
  VkPipelineRasterizationStateCreateInfo rs{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  rs.polygonMode = VK_POLYGON_MODE_FILL;
  rs.cullMode = VK_CULL_MODE_NONE;
  rs.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  rs.lineWidth = 1;
  VkPipelineMultisampleStateCreateInfo ms{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  ms.rasterizationSamples = t.samples;
  ms.sampleShadingEnable = v.sample_shading ? VK_TRUE : VK_FALSE;
  ms.minSampleShading = v.min_sample_shading;
  VkPipelineColorBlendAttachmentState blend_att{};
  blend_att.colorWriteMask = 0xf;
  VkPipelineColorBlendStateCreateInfo cb{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  cb.attachmentCount = 1;
  cb.pAttachments = &blend_att;
  VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  info.stageCount = 2;
  info.pStages = stages.data();
  info.pVertexInputState = &vi;
  info.pInputAssemblyState = &ia;
  info.pViewportState = &vp;
  info.pRasterizationState = &rs;
  info.pMultisampleState = &ms;
  info.pColorBlendState = &cb;
  info.layout = s.layout;
  info.renderPass = t.pass;
  VkPipeline p;
  check(vkCreateGraphicsPipelines(g.device, VK_NULL_HANDLE, 1, &info, nullptr, &p), "vkCreateGraphicsPipelines");
  return p;
}

std::vector<float> render(const Variant& v, VkPipeline pipeline, int sampler) {
  const Target& t = s.targets[v.samples == VK_SAMPLE_COUNT_1_BIT ? 0 : 1];
  Push push{};
  push.mvp = v.perspective ? perspective_view() : flat_view();
  std::memcpy(push.row0, kTransforms[v.index], 4 * sizeof(float));
  std::memcpy(push.row1, kTransforms[v.index] + 4, 4 * sizeof(float));
  push.index[0] = v.index;
  submit([&](VkCommandBuffer cb) {
    VkClearValue clear{};
    VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    begin.renderPass = t.pass;
    begin.framebuffer = t.framebuffer;
    begin.renderArea = {{0, 0}, {kSize, kSize}};
    begin.clearValueCount = 1;
    begin.pClearValues = &clear;
    vkCmdBeginRenderPass(cb, &begin, VK_SUBPASS_CONTENTS_INLINE);
    vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, s.layout, 0, 1, &s.sets[sampler], 0, nullptr);
    vkCmdPushConstants(cb, s.layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(Push), &push);
    VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cb, 0, 1, &s.vertices.buffer, &offset);
    vkCmdBindIndexBuffer(cb, s.indices.buffer, 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(cb, s.index_count, 1, 0, 0, 0);
    vkCmdEndRenderPass(cb);
    VkBufferImageCopy copy{};
    copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    copy.imageExtent = {kSize, kSize, 1};
    vkCmdCopyImageToBuffer(cb, t.result.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, s.readback.buffer, 1, &copy);
  });
  std::vector<float> out(kSize * kSize * 4);
  std::memcpy(out.data(), s.readback.map, out.size() * sizeof(float));
  return out;
}

// Distance in pixels from pixel (x, y)'s centre to the nearest triangle edge of the flat view's grid.
float edge_distance(uint32_t x, uint32_t y) {
  const float lo = (1.0f - kExtent) * 0.5f * kSize, cell = kExtent * kSize / kCells;
  const float u = (x + 0.5f - lo) / cell, w = (y + 0.5f - lo) / cell;
  if (u < 0 || w < 0 || u > kCells || w > kCells) return 1e9f;  // outside the plane
  const float fu = u - std::floor(u), fw = w - std::floor(w);
  float d = std::min({fu, 1 - fu, fw, 1 - fw}) * cell;
  return std::min(d, std::fabs(fu - fw) * cell / std::sqrt(2.0f));
}

void write_pgm(const std::string& path, const std::vector<float>& diff) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return;
  std::fprintf(f, "P5\n%u %u\n255\n", kSize, kSize);
  for (float d : diff) std::fputc(static_cast<int>(std::min(1.0f, d * 4.0f) * 255.0f + 0.5f), f);
  std::fclose(f);
}

void setup(const std::string& dir) {
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "mip_repro";
  app.apiVersion = VK_API_VERSION_1_2;
  const char* layers[] = {"VK_LAYER_KHRONOS_validation"};
  const char* exts[] = {VK_EXT_DEBUG_UTILS_EXTENSION_NAME};
  VkDebugUtilsMessengerCreateInfoEXT dbg{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  dbg.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  dbg.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                    VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  dbg.pfnUserCallback = on_message;
  const bool validate = std::getenv("MIP_REPRO_NO_VALIDATION") == nullptr;
  VkInstanceCreateInfo ici{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  ici.pNext = validate ? &dbg : nullptr;
  ici.pApplicationInfo = &app;
  ici.enabledLayerCount = validate ? 1 : 0;
  ici.ppEnabledLayerNames = layers;
  ici.enabledExtensionCount = validate ? 1 : 0;
  ici.ppEnabledExtensionNames = exts;
  check(vkCreateInstance(&ici, nullptr, &g.instance), "vkCreateInstance (is VK_LAYER_KHRONOS_validation installed?)");
  if (validate) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(g.instance, "vkCreateDebugUtilsMessengerEXT"));
    check(create(g.instance, &dbg, nullptr, &g.messenger), "vkCreateDebugUtilsMessengerEXT");
  }
  uint32_t n = 1;
  VkResult r = vkEnumeratePhysicalDevices(g.instance, &n, &g.phys);
  if (n == 0 || (r != VK_SUCCESS && r != VK_INCOMPLETE)) {
    std::fprintf(stderr, "no Vulkan device\n");
    std::exit(1);
  }
  VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
  VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &driver};
  vkGetPhysicalDeviceProperties2(g.phys, &props);
  std::printf("device: %s; driver: %s %s; validation %s\n", props.properties.deviceName, driver.driverName,
              driver.driverInfo, validate ? "on" : "off");
  VkPhysicalDeviceFeatures have{};
  vkGetPhysicalDeviceFeatures(g.phys, &have);
  if (!have.sampleRateShading) {
    std::fprintf(stderr, "sampleRateShading unsupported\n");
    std::exit(1);
  }
  vkGetPhysicalDeviceMemoryProperties(g.phys, &g.mem);
  uint32_t fc = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(g.phys, &fc, nullptr);
  std::vector<VkQueueFamilyProperties> fams(fc);
  vkGetPhysicalDeviceQueueFamilyProperties(g.phys, &fc, fams.data());
  while (g.family < fc && !(fams[g.family].queueFlags & VK_QUEUE_GRAPHICS_BIT)) ++g.family;
  const float prio = 1;
  VkDeviceQueueCreateInfo qci{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  qci.queueFamilyIndex = g.family;
  qci.queueCount = 1;
  qci.pQueuePriorities = &prio;
  VkPhysicalDeviceFeatures want{};
  want.sampleRateShading = VK_TRUE;  // sample shading and interpolateAtOffset (InterpolationFunction)
  VkDeviceCreateInfo dci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  dci.queueCreateInfoCount = 1;
  dci.pQueueCreateInfos = &qci;
  dci.pEnabledFeatures = &want;
  check(vkCreateDevice(g.phys, &dci, nullptr, &g.device), "vkCreateDevice");
  vkGetDeviceQueue(g.device, g.family, 0, &g.queue);
  VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pci.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pci.queueFamilyIndex = g.family;
  check(vkCreateCommandPool(g.device, &pci, nullptr, &g.pool), "vkCreateCommandPool");

  s.vert = load_module(dir + "/mip_repro.vert.spv");
  s.frag = load_module(dir + "/mip_repro.frag.spv");
  s.frag_centroid = load_module(dir + "/mip_repro_centroid.frag.spv");

  // Noise texture and its box-filtered mip chain, RGBA8 UNORM.
  std::vector<uint8_t> texels;
  std::vector<VkBufferImageCopy> copies;
  std::vector<float> level(kTex * kTex * 4);
  uint32_t seed = 12345;
  for (float& c : level) {
    seed = seed * 1664525u + 1013904223u;
    c = float(seed >> 24) / 255.0f;
  }
  for (uint32_t l = 0, w = kTex; l < kLevels; ++l, w /= 2) {
    VkBufferImageCopy c{};
    c.bufferOffset = texels.size();
    c.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, l, 0, 1};
    c.imageExtent = {w, w, 1};
    copies.push_back(c);
    for (size_t i = 0; i < size_t(w) * w * 4; ++i) {
      texels.push_back(static_cast<uint8_t>(std::lround(((i % 4) == 3 ? 1.0f : level[i]) * 255.0f)));
    }
    if (w > 1) {
      std::vector<float> next((w / 2) * (w / 2) * 4);
      for (uint32_t y = 0; y < w / 2; ++y)
        for (uint32_t x = 0; x < w / 2; ++x)
          for (int ch = 0; ch < 4; ++ch) {
            auto at = [&](uint32_t xx, uint32_t yy) { return level[(yy * w + xx) * 4 + ch]; };
            next[(y * (w / 2) + x) * 4 + ch] =
                0.25f * (at(2 * x, 2 * y) + at(2 * x + 1, 2 * y) + at(2 * x, 2 * y + 1) + at(2 * x + 1, 2 * y + 1));
          }
      level = next;
    }
  }
  Buffer staging = make_buffer(texels.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
  std::memcpy(staging.map, texels.data(), texels.size());
  Image tex = make_image(VK_FORMAT_R8G8B8A8_UNORM, kTex, kTex, kLevels, VK_SAMPLE_COUNT_1_BIT,
                         VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT);
  submit([&](VkCommandBuffer cb) {
    barrier(cb, tex.image, kLevels, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
            VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT);
    vkCmdCopyBufferToImage(cb, staging.buffer, tex.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           static_cast<uint32_t>(copies.size()), copies.data());
    barrier(cb, tex.image, kLevels, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
            VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT,
            VK_ACCESS_SHADER_READ_BIT);
  });

  // Samplers as fcomb's host/render/gpu_textures.cpp maps glTF LINEAR_MIPMAP_LINEAR (0) and LINEAR (1).
  VkSampler samplers[2];
  for (int i = 0; i < 2; ++i) {
    VkSamplerCreateInfo si{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    si.magFilter = VK_FILTER_LINEAR;
    si.minFilter = VK_FILTER_LINEAR;
    si.mipmapMode = i == 0 ? VK_SAMPLER_MIPMAP_MODE_LINEAR : VK_SAMPLER_MIPMAP_MODE_NEAREST;
    si.addressModeU = si.addressModeV = si.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    si.minLod = 0;
    si.maxLod = i == 0 ? VK_LOD_CLAMP_NONE : 0.25f;
    si.borderColor = VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK;
    check(vkCreateSampler(g.device, &si, nullptr, &samplers[i]), "vkCreateSampler");
  }
  const VkDescriptorSetLayoutBinding bindings[3] = {
      {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
      {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
      {2, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}};
  VkDescriptorSetLayoutCreateInfo dl{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  dl.bindingCount = 3;
  dl.pBindings = bindings;
  check(vkCreateDescriptorSetLayout(g.device, &dl, nullptr, &s.set_layout), "vkCreateDescriptorSetLayout");
  VkPushConstantRange range{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(Push)};
  VkPipelineLayoutCreateInfo pl{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  pl.setLayoutCount = 1;
  pl.pSetLayouts = &s.set_layout;
  pl.pushConstantRangeCount = 1;
  pl.pPushConstantRanges = &range;
  check(vkCreatePipelineLayout(g.device, &pl, nullptr, &s.layout), "vkCreatePipelineLayout");
  const VkDescriptorPoolSize ps[3] = {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 2},
                                      {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2},
                                      {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 2}};
  VkDescriptorPoolCreateInfo dp{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  dp.maxSets = 2;
  dp.poolSizeCount = 3;
  dp.pPoolSizes = ps;
  VkDescriptorPool pool;
  check(vkCreateDescriptorPool(g.device, &dp, nullptr, &pool), "vkCreateDescriptorPool");
  VkDescriptorSetLayout layouts[2] = {s.set_layout, s.set_layout};
  VkDescriptorSetAllocateInfo da{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  da.descriptorPool = pool;
  da.descriptorSetCount = 2;
  da.pSetLayouts = layouts;
  check(vkAllocateDescriptorSets(g.device, &da, s.sets), "vkAllocateDescriptorSets");
  Buffer ssbo = make_buffer(sizeof(kTransforms), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  Buffer ubo = make_buffer(sizeof(kTransforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
  std::memcpy(ssbo.map, kTransforms, sizeof(kTransforms));  // vec4 members: std430 and std140 agree
  std::memcpy(ubo.map, kTransforms, sizeof(kTransforms));
  for (int i = 0; i < 2; ++i) {
    VkDescriptorImageInfo ii{samplers[i], tex.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    VkDescriptorBufferInfo bs{ssbo.buffer, 0, VK_WHOLE_SIZE}, bu{ubo.buffer, 0, VK_WHOLE_SIZE};
    VkWriteDescriptorSet w[3] = {};
    for (int k = 0; k < 3; ++k) {
      w[k].sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
      w[k].dstSet = s.sets[i];
      w[k].dstBinding = k;
      w[k].descriptorCount = 1;
    }
    w[0].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    w[0].pImageInfo = &ii;
    w[1].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    w[1].pBufferInfo = &bs;
    w[2].descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    w[2].pBufferInfo = &bu;
    vkUpdateDescriptorSets(g.device, 3, w, 0, nullptr);
  }

  // The plane: (kCells + 1)^2 vertices, xy in [-1, 1], uv in [0, 1]; cell diagonals from (i, j) to (i+1, j+1).
  std::vector<float> verts;
  for (uint32_t j = 0; j <= kCells; ++j)
    for (uint32_t i = 0; i <= kCells; ++i) {
      const float u = float(i) / kCells, v = float(j) / kCells;
      verts.insert(verts.end(), {2 * u - 1, 2 * v - 1, 0, u, v});
    }
  std::vector<uint32_t> idx;
  for (uint32_t j = 0; j < kCells; ++j)
    for (uint32_t i = 0; i < kCells; ++i) {
      const uint32_t a = j * (kCells + 1) + i, b2 = a + 1, c = a + kCells + 2, d = a + kCells + 1;
      idx.insert(idx.end(), {a, b2, c, a, c, d});
    }
  s.index_count = static_cast<uint32_t>(idx.size());
  s.vertices = make_buffer(verts.size() * sizeof(float), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
  std::memcpy(s.vertices.map, verts.data(), verts.size() * sizeof(float));
  s.indices = make_buffer(idx.size() * sizeof(uint32_t), VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
  std::memcpy(s.indices.map, idx.data(), idx.size() * sizeof(uint32_t));
  s.readback = make_buffer(kSize * kSize * 4 * sizeof(float), VK_BUFFER_USAGE_TRANSFER_DST_BIT);
  s.targets[0] = make_target(VK_SAMPLE_COUNT_1_BIT);
  s.targets[1] = make_target(VK_SAMPLE_COUNT_4_BIT);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : ".";
  const std::string dump = argc > 2 ? argv[2] : "";  // optional folder for diff images (PGM, 4x gain)
  if (const char* e = std::getenv("MIP_REPRO_SIZE")) kSize = std::atoi(e);
  if (const char* e = std::getenv("MIP_REPRO_TEX")) kTex = std::atoi(e);
  if (const char* e = std::getenv("MIP_REPRO_CELLS")) kCells = std::atoi(e);
  if (const char* e = std::getenv("MIP_REPRO_EXTENT")) kExtent = std::atof(e);
  kLevels = 1;
  while ((1u << (kLevels - 1)) < kTex) ++kLevels;
  std::printf("target %ux%u, texture %ux%u (%u levels), plane %ux%u cells spanning %.1f px (%.2f px per texel)\n",
              kSize, kSize, kTex, kTex, kLevels, kCells, kCells, kExtent * kSize, kExtent * kSize / kTex);
  setup(dir);
  const auto S1 = VK_SAMPLE_COUNT_1_BIT, S4 = VK_SAMPLE_COUNT_4_BIT;
  // name, samples, sampleShadingEnable, minSampleShading, centroid, mode, perspective[, transform, reference mode]
  const std::vector<Variant> variants = {
      {"flat s1 texture(v_uv)", S1, false, 0, false, 0, false},
      {"flat s4 texture(v_uv)", S4, false, 0, false, 0, false},
      {"flat s4 sampleShading min 1.0", S4, true, 1.0f, false, 0, false},
      {"flat s4 sampleShading min 0.25", S4, true, 0.25f, false, 0, false},
      {"flat s4 centroid v_uv", S4, false, 0, true, 0, false},
      {"flat s1 centroid v_uv", S1, false, 0, true, 0, false},
      {"flat s4 textureGrad(dFdx,dFdy)", S4, false, 0, false, 2, false},
      {"flat s4 textureGrad(dFdxFine,dFdyFine)", S4, false, 0, false, 4, false},
      {"flat s4 textureGrad(dFdxCoarse,dFdyCoarse)", S4, false, 0, false, 5, false},
      {"flat s4 textureLod(0)", S4, false, 0, false, 3, false},
      {"flat s4 grad of interpolateAtOffset(v_uv,0)", S4, false, 0, false, 6, false},
      {"flat s4 texture(interpolateAtOffset(v_uv,0))", S4, false, 0, false, 7, false},
      {"flat s4 slot_uv, push-constant xf", S4, false, 0, false, 1, false},
      {"flat s4 slot_uv, push-constant xf, TEXCOORD_1", S4, false, 0, false, 1, false, 1},
      {"flat s1 slot_uv, SSBO xf [fcomb]", S1, false, 0, false, 9, false},
      {"flat s4 slot_uv, SSBO xf [fcomb default]", S4, false, 0, false, 9, false},
      {"flat s4 slot_uv, SSBO xf, TEXCOORD_1", S4, false, 0, false, 9, false, 1},
      {"flat s4 slot_uv, SSBO xf, sampleShading 1.0", S4, true, 1.0f, false, 9, false},
      {"flat s4 slot_uv, UBO xf", S4, false, 0, false, 10, false},
      {"flat s4 slot_uv, UBO xf, TEXCOORD_1", S4, false, 0, false, 10, false, 1},
      {"flat s4 SSBO uv, textureGrad of v_uv0", S4, false, 0, false, 13, false},
      {"flat s4 FIX grad(varyings) x SSBO xf", S4, false, 0, false, 11, false},
      {"flat s4 FIX grad(varyings) x SSBO xf, TC_1", S4, false, 0, false, 11, false, 1},
      {"flat s4 FIX xf in vertex shader", S4, false, 0, false, 12, false},
      {"flat s4 FIX xf in vertex shader, TEXCOORD_1", S4, false, 0, false, 12, false, 1},
      {"persp s1 texture(v_uv)", S1, false, 0, false, 0, true},
      {"persp s4 texture(v_uv)", S4, false, 0, false, 0, true},
      {"persp s4 slot_uv, SSBO xf [fcomb default]", S4, false, 0, false, 9, true},
      {"persp s4 slot_uv, UBO xf", S4, false, 0, false, 10, true},
      {"persp s4 FIX grad(varyings) x SSBO xf", S4, false, 0, false, 11, true},
      {"persp s4 FIX xf in vertex shader", S4, false, 0, false, 12, true},
      // Same sampler (trilinear) both sides, against texture(v_uv): for a minified texture (MIP_REPRO_TEX=1024).
      {"flat s4 SSBO xf vs texture(v_uv), trilinear", S4, false, 0, false, 9, false, 0, 0},
      {"flat s4 UBO xf vs texture(v_uv), trilinear", S4, false, 0, false, 10, false, 0, 0},
      {"flat s4 FIX grad x SSBO xf vs texture(v_uv)", S4, false, 0, false, 11, false, 0, 0},
      {"flat s4 FIX grad x SSBO xf, TC_1 vs tex(v_uv)", S4, false, 0, false, 11, false, 1, 0},
      {"flat s4 FIX vertex xf vs texture(v_uv)", S4, false, 0, false, 12, false, 0, 0},
      {"persp s4 SSBO xf vs texture(v_uv), trilinear", S4, false, 0, false, 9, true, 0, 0},
      {"persp s4 FIX grad x SSBO xf vs texture(v_uv)", S4, false, 0, false, 11, true, 0, 0},
      {"persp s4 FIX vertex xf vs texture(v_uv)", S4, false, 0, false, 12, true, 0, 0},
  };
  std::printf("%-48s %9s %9s %9s %12s  %s\n", "variant", "max diff", "% pixels", "% plane", "% diff @edge",
              "compared with");
  for (size_t vi = 0; vi < variants.size(); ++vi) {
    const Variant& v = variants[vi];
    const Target& t = s.targets[v.samples == S1 ? 0 : 1];
    VkPipeline p = make_pipeline(v, t);
    const std::vector<float> a = render(v, p, 0);
    std::vector<float> b;
    if (v.ref_mode < 0) {
      b = render(v, p, 1);
    } else {
      Variant r = v;
      r.mode = v.ref_mode;
      VkPipeline pr = make_pipeline(r, t);
      b = render(r, pr, 0);
      vkDestroyPipeline(g.device, pr, nullptr);
    }
    vkDestroyPipeline(g.device, p, nullptr);
    float max_diff = 0;
    uint32_t differ = 0, covered = 0, differ_edge = 0;
    std::vector<float> diff(kSize * kSize);
    for (uint32_t y = 0; y < kSize; ++y)
      for (uint32_t x = 0; x < kSize; ++x) {
        const size_t i = y * kSize + x;
        float d = 0;
        for (int c = 0; c < 3; ++c) d = std::max(d, std::fabs(a[i * 4 + c] - b[i * 4 + c]));
        diff[i] = d;
        max_diff = std::max(max_diff, d);
        covered += b[i * 4 + 3] > 0 ? 1 : 0;
        if (d > 1.0f / 255.0f) {
          ++differ;
          if (!v.perspective && edge_distance(x, y) <= 2.0f) ++differ_edge;
        }
      }
    char edge[32] = "-";
    if (!v.perspective && differ > 0) std::snprintf(edge, sizeof edge, "%.1f", 100.0 * differ_edge / differ);
    std::printf("%-48s %9.4f %9.3f %9.3f %12s  %s\n", v.name, max_diff, 100.0 * differ / (kSize * kSize),
                covered ? 100.0 * differ / covered : 0.0, edge,
                v.ref_mode < 0 ? "level-0 sampler" : "texture(v_uv), trilinear");
    if (!dump.empty()) write_pgm(dump + "/diff_" + std::to_string(vi) + ".pgm", diff);
  }

  // Diagnostics (trilinear sampler): textureQueryLod and the derivatives, per variant state.
  std::printf("\n%-48s %10s %10s %12s %12s\n", "diagnostic (trilinear sampler)", "max lod.x", "% lod.x>0",
              "max |dUV|tex", "median");
  struct Diag {
    Variant v;
    int lod_mode, deriv_mode;
  };
  const std::vector<Diag> diags = {
      {{"flat s1 v_uv", S1, false, 0, false, 0, false}, 20, 21},
      {{"flat s4 v_uv", S4, false, 0, false, 0, false}, 20, 21},
      {{"flat s4 centroid v_uv", S4, false, 0, true, 0, false}, 20, 21},
      {{"flat s4 v_uv, sampleShading 1.0", S4, true, 1.0f, false, 0, false}, 20, 21},
      {{"flat s1 slot_uv, SSBO xf", S1, false, 0, false, 0, false}, 23, 24},
      {{"flat s4 slot_uv, SSBO xf", S4, false, 0, false, 0, false}, 23, 24},
      {{"persp s1 v_uv", S1, false, 0, false, 0, true}, 20, 21},
      {{"persp s4 v_uv", S4, false, 0, false, 0, true}, 20, 21},
      {{"persp s4 slot_uv, SSBO xf", S4, false, 0, false, 0, true}, 23, 24},
  };
  for (const Diag& dg : diags) {
    Variant v = dg.v;
    const Target& t = s.targets[v.samples == S1 ? 0 : 1];
    v.mode = dg.lod_mode;
    VkPipeline pl = make_pipeline(v, t);
    const std::vector<float> lod = render(v, pl, 0);
    vkDestroyPipeline(g.device, pl, nullptr);
    v.mode = dg.deriv_mode;
    VkPipeline pd = make_pipeline(v, t);
    const std::vector<float> der = render(v, pd, 0);
    vkDestroyPipeline(g.device, pd, nullptr);
    float max_lod = 0, max_der = 0;
    uint32_t pos = 0;
    std::vector<float> ders;
    for (uint32_t i = 0; i < kSize * kSize; ++i) {
      if (lod[i * 4 + 3] <= 0) continue;  // background
      max_lod = std::max(max_lod, lod[i * 4]);
      pos += lod[i * 4] > 1e-4f ? 1 : 0;
      const float d = std::max(der[i * 4], der[i * 4 + 1]);
      max_der = std::max(max_der, d);
      ders.push_back(d);
    }
    std::nth_element(ders.begin(), ders.begin() + ders.size() / 2, ders.end());
    std::printf("%-48s %10.4f %10.3f %12.4f %12.4f\n", v.name, max_lod, 100.0 * pos / (kSize * kSize), max_der,
                ders[ders.size() / 2]);
  }
  // MIP_REPRO_BENCH=N: N rounds, each rendering every mode once (4x MSAA, flat view, trilinear sampler; the time
  // includes the read-back); prints the fastest round per mode (the machine may be busy).
  if (const char* e = std::getenv("MIP_REPRO_BENCH")) {
    const int n = std::max(1, std::atoi(e));
    const std::pair<const char*, int> modes[] = {{"texture(v_uv)", 0},
                                                 {"slot_uv, SSBO xf [fcomb]", 9},
                                                 {"slot_uv, UBO xf", 10},
                                                 {"FIX grad(varyings) x SSBO xf", 11},
                                                 {"FIX xf in vertex shader", 12}};
    std::vector<VkPipeline> pipes;
    std::vector<double> best;
    for (const auto& [name, mode] : modes) {
      Variant v{name, S4, false, 0, false, mode, false};
      pipes.push_back(make_pipeline(v, s.targets[1]));
      render(v, pipes.back(), 0);  // warm-up (JIT)
      best.push_back(1e30);
    }
    for (int i = 0; i < n; ++i)
      for (size_t m = 0; m < pipes.size(); ++m) {
        Variant v{modes[m].first, S4, false, 0, false, modes[m].second, false};
        const auto t0 = std::chrono::steady_clock::now();
        render(v, pipes[m], 0);
        best[m] =
            std::min(best[m], std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      }
    std::printf("\n%-48s %12s\n", "timing (s4, flat, trilinear), fastest of N", "ms / render");
    for (size_t m = 0; m < pipes.size(); ++m) {
      std::printf("%-48s %12.2f\n", modes[m].first, best[m]);
      vkDestroyPipeline(g.device, pipes[m], nullptr);
    }
  }
  vkDeviceWaitIdle(g.device);
  std::printf("\nvalidation messages (warning or error): %d\n", g_validation_messages);
  return g_validation_messages == 0 ? 0 : 3;
}
