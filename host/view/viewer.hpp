// The viewer's frame loop: input -> (camera, model, n) -> the offscreen Renderer (the same one `fcomb render` uses,
// same shading, same 4x MSAA resolve) -> exposure and tone map and host sRGB encoding exactly as the PNG writer does
// -> overlay -> present.
// Draws only when something changed (input, resize, expose), except with a frame budget (--frames), when it draws
// continuously so the frame time is measured back to back.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "fcomb/vk/device.hpp"
#include "fcomb/vk/surface.hpp"
#include "render/frame_setup.hpp"
#include "image/image_output.hpp"
#include "scene/scene.hpp"
#include "shading/shading_plan.hpp"
#include "image/tone_mapping.hpp"
#include "view/window.hpp"

namespace fcomb::view {

struct ViewerOptions {
  std::string scene_label;           // the title's scene name
  render::FrameOptions frame;        // initial size, camera, light, ambient
  render::ShadingOptions shading;    // as `render` would plan it
  render::DisplayTransform display;  // exposure and tone map, as `render` applies them to its PNG
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_4_BIT;
  uint64_t frames = 0;  // 0: until the window closes or Esc / Q
  bool overlay = true;
  bool read_back = false;  // read every presented image back from the swapchain (for --screenshot)
  bool verbose = false;    // one stderr line per presented frame
};

struct ViewerResult {
  uint64_t frames = 0;
  double first_frame_ms = 0.0;  // includes building the first pipeline
  double mean_frame_ms = 0.0;   // frames after the first (0 when there was one): render + encode + present
  double mean_render_ms = 0.0;  // of those, the renderer's submit + wait + readback
  std::string model;
  std::string shininess;
  VkExtent2D extent{};
  VkFormat format = VK_FORMAT_UNDEFINED;
  std::optional<render::Rgb8Image> last_presented;  // with read_back: the last image, read from the swapchain
};

// `device` must present to `surface` (checked: vk::UnsupportedError otherwise). Throws render::InputError /
// fcomb::DomainError for options `render` would refuse too.
ViewerResult run_viewer(Window& window, const vk::Device& device, const vk::Surface& surface,
                        const render::Scene& scene, const ViewerOptions& options);

// The text lines of the overlay and the window title, from the state of the frame.
std::string window_title(const std::string& scene, const std::string& model, const std::string& shininess);

}  // namespace fcomb::view
