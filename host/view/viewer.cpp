#include "view/viewer.hpp"

#include <chrono>
#include <cstdio>
#include <memory>

#include <fmt/format.h>

#include "fcomb/vk/error.hpp"
#include "image/image_output.hpp"
#include "render/render_targets.hpp"
#include "render/renderer.hpp"
#include "image/srgb_encoder.hpp"
#include "view/orbit_camera.hpp"
#include "view/overlay.hpp"
#include "view/presenter.hpp"
#include "view/viewer_state.hpp"

namespace fcomb::view {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

std::unique_ptr<render::Renderer> make_renderer(const vk::Device& device, const render::Scene& scene, VkExtent2D e,
                                                VkSampleCountFlagBits samples) {
  render::check_image_size(device, e.width, e.height);
  render::check_target_memory(device, render::choose_formats(device), e.width, e.height, samples);
  return std::make_unique<render::Renderer>(device, scene, e.width, e.height, samples);
}

}  // namespace

std::string window_title(const std::string& scene, const std::string& model, const std::string& shininess) {
  return fmt::format("fcomb view - {} - {} - {}", scene, model, shininess);
}

ViewerResult run_viewer(Window& window, const vk::Device& device, const vk::Surface& surface,
                        const render::Scene& scene, const ViewerOptions& o) {
  ViewerState state(scene, o.shading);
  OrbitCamera camera(scene, o.frame.camera, o.frame.width, o.frame.height);
  Presenter presenter(device, surface, {o.frame.width, o.frame.height});
  if (o.read_back && !presenter.can_read_back()) {
    throw vk::UnsupportedError("this surface does not allow reading swapchain images back (no TRANSFER_SRC usage)");
  }
  std::unique_ptr<render::Renderer> renderer = make_renderer(device, scene, presenter.extent(), o.samples);
  camera.resize(presenter.extent().width, presenter.extent().height);

  const render::Srgb8Encoder encoder;  // to_srgb8's bytes, without a pow per channel
  ViewerResult result;
  double later_frames_ms = 0.0;
  double later_render_ms = 0.0;
  double last_frame_ms = -1.0;
  bool dirty = true;
  bool swapchain_stale = false;
  std::string title;

  while (!window.should_close() && (o.frames == 0 || result.frames < o.frames)) {
    if (dirty || swapchain_stale || o.frames > 0) {
      window.poll_events();
    } else {
      window.wait_events();
    }
    bool quit = false;
    for (const InputEvent& e : window.take_events()) {
      if (e.type == InputEvent::Type::drag) {
        camera.orbit(e.dx, e.dy);
      } else if (e.type == InputEvent::Type::scroll) {
        camera.zoom(e.dy);
      } else if (e.key == Key::quit) {
        quit = true;
      } else if (e.key == Key::reset) {
        camera.reset();
        state.reset();
      } else if (!state.apply(e.key) && !state.refusal().empty()) {
        std::fprintf(stderr, "fcomb view: warning: %s; kept %s, %s\n", state.refusal().c_str(),
                     state.model_label().c_str(), state.shininess_label().c_str());
      }
      dirty = true;
    }
    if (quit) break;
    if (window.take_exposed()) dirty = true;
    if (window.take_resized()) swapchain_stale = true;

    if (swapchain_stale) {
      const VkExtent2D size = window.framebuffer_size();
      if (size.width == 0 || size.height == 0) {  // minimised: nothing to draw until it has a size again
        window.wait_events();
        continue;
      }
      presenter.recreate(size);
      const VkExtent2D e = presenter.extent();
      const VkExtent2D r = renderer->targets().extent();
      if (e.width != r.width || e.height != r.height) {
        renderer.reset();
        renderer = make_renderer(device, scene, e, o.samples);
        camera.resize(e.width, e.height);
      }
      swapchain_stale = false;
      dirty = true;
    }
    if (!dirty && o.frames == 0) continue;

    const auto start = Clock::now();
    const VkExtent2D e = presenter.extent();
    render::FrameOptions frame_options = o.frame;
    frame_options.width = e.width;
    frame_options.height = e.height;
    frame_options.camera = camera.overrides();
    const render::PreparedFrame frame = render::prepare_frame(scene, frame_options);
    const render::RenderOutput out = renderer->render(frame.settings, state.plan());
    render::Rgb8Image image = encoder.encode(render::apply_display_transform(out.image, o.display).image);
    if (o.overlay) {
      const std::string ms = last_frame_ms < 0.0 ? std::string("-") : fmt::format("{:.1f}", last_frame_ms);
      draw_overlay(image, {fmt::format("{}  {}", state.model_label(), state.shininess_label()),
                           fmt::format("frame {} ms  {}x{}", ms, e.width, e.height)});
    }
    const std::string next_title = window_title(o.scene_label, state.model_label(), state.shininess_label());
    if (next_title != title) {
      window.set_title(next_title);
      title = next_title;
    }
    render::Rgb8Image back;
    if (!presenter.present(image, o.read_back ? &back : nullptr)) {
      swapchain_stale = true;  // possibly not shown: rebuild and draw again
      continue;
    }
    last_frame_ms = ms_since(start);
    if (result.frames == 0) {
      result.first_frame_ms = last_frame_ms;
    } else {
      later_frames_ms += last_frame_ms;
      later_render_ms += out.timings.submit_ms;
    }
    ++result.frames;
    if (o.read_back) result.last_presented = std::move(back);
    dirty = false;
    if (o.verbose) {
      std::fprintf(stderr, "fcomb view: frame %llu presented: %s, %s, %ux%u, %.1f ms\n",
                   static_cast<unsigned long long>(result.frames), state.model_label().c_str(),
                   state.shininess_label().c_str(), e.width, e.height, last_frame_ms);
      std::fflush(stderr);
    }
  }
  device.wait_idle();
  if (result.frames > 1) {
    result.mean_frame_ms = later_frames_ms / static_cast<double>(result.frames - 1);
    result.mean_render_ms = later_render_ms / static_cast<double>(result.frames - 1);
  }
  result.model = state.model_label();
  result.shininess = state.shininess_label();
  result.extent = presenter.extent();
  result.format = presenter.format();
  return result;
}

}  // namespace fcomb::view
