// The GLFW side of the viewer: library start-up (one-line errors when there is no display), a window without a
// client API for Vulkan, its surface, and the input it received since the last look, already reduced to what the
// viewer reacts to (keys, drags, wheel, resize, expose). Nothing here calls Vulkan except surface creation.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/input_failure.hpp"
#include "fcomb/vk/instance.hpp"
#include "fcomb/vk/surface.hpp"
#include "view/viewer_state.hpp"

struct GLFWwindow;

namespace fcomb::view {

// No display, no Vulkan loader for GLFW, a window or surface that cannot be made: bad environment, exit 2.
class WindowError : public io::InputFailure {
 public:
  using io::InputFailure::InputFailure;
};

// glfwInit / glfwTerminate. One per process.
class Glfw {
 public:
  Glfw();
  ~Glfw();
  Glfw(const Glfw&) = delete;
  Glfw& operator=(const Glfw&) = delete;
  // The instance extensions glfwCreateWindowSurface needs (VK_KHR_surface and the platform's).
  static std::vector<std::string> required_instance_extensions();
};

struct InputEvent {
  enum class Type { key, drag, scroll };
  Type type = Type::key;
  Key key = Key::quit;
  double dx = 0.0;  // drag: pixels; scroll: wheel steps in dy
  double dy = 0.0;
};

class Window {
 public:
  Window(uint32_t width, uint32_t height, const std::string& title);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  // The surface, owned by `instance`'s side of the layer; must be destroyed before this window.
  vk::Surface create_surface(const vk::Instance& instance) const;

  bool should_close() const;
  void set_title(const std::string& title);
  VkExtent2D framebuffer_size() const;

  // Blocks until an event arrives (nothing to draw) or just polls (a frame is due).
  void wait_events() const;
  void poll_events() const;
  // Events since the last call. `resized` / `exposed` are reported (and cleared) separately.
  std::vector<InputEvent> take_events();
  bool take_resized();
  bool take_exposed();

 private:
  struct State;
  GLFWwindow* window_ = nullptr;
  std::unique_ptr<State> state_;
};

}  // namespace fcomb::view
