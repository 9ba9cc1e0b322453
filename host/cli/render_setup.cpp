#include "cli/render_setup.hpp"

#include <fmt/format.h>

#include "scene/input_error.hpp"
#include "render/render_targets.hpp"

namespace fcomb::cli {

RenderSession open_render_session(const render::CommonCliOptions& c, const SessionExtensions& extensions) {
  RenderSession s{open_session(c.device, c.validation, extensions)};
  const vk::Device& device = s.device();
  if (!device.queue_has_graphics()) {
    throw DeviceSetupError(fmt::format("device '{}' has no graphics queue", device.info().name));
  }
  render::check_image_size(device, c.width, c.height);
  const render::TargetFormats formats = render::choose_formats(device);
  s.samples = render::choose_samples(device, formats, render::requested_samples(c));
  render::check_target_memory(device, formats, c.width, c.height, s.samples);
  return s;
}

}  // namespace fcomb::cli
