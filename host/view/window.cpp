#include "view/window.hpp"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <algorithm>
#include <optional>
#include <string>
#include <utility>

#include "fcomb/vk/error.hpp"

namespace fcomb::view {
namespace {

// GLFW reports failures through a callback; the last text makes the one-line error.
std::string& last_glfw_error() {
  static std::string text;
  return text;
}

void on_glfw_error(int /*code*/, const char* description) { last_glfw_error() = description ? description : "?"; }

std::string glfw_error_or(const char* fallback) {
  return last_glfw_error().empty() ? std::string(fallback) : last_glfw_error();
}

std::optional<Key> key_for(int glfw_key) {
  switch (glfw_key) {
    case GLFW_KEY_LEFT: return Key::left;
    case GLFW_KEY_RIGHT: return Key::right;
    case GLFW_KEY_UP: return Key::up;
    case GLFW_KEY_DOWN: return Key::down;
    case GLFW_KEY_R: return Key::reset;
    case GLFW_KEY_ESCAPE:
    case GLFW_KEY_Q: return Key::quit;
    default: break;
  }
  if (glfw_key >= GLFW_KEY_1 && glfw_key <= GLFW_KEY_9) {
    return static_cast<Key>(static_cast<int>(Key::digit1) + (glfw_key - GLFW_KEY_1));
  }
  // The keypad's digits mean the same (GLFW reports them as their own keys whatever Num Lock says).
  if (glfw_key >= GLFW_KEY_KP_1 && glfw_key <= GLFW_KEY_KP_9) {
    return static_cast<Key>(static_cast<int>(Key::digit1) + (glfw_key - GLFW_KEY_KP_1));
  }
  return std::nullopt;
}

}  // namespace

struct Window::State {
  std::vector<InputEvent> events;
  bool resized = false;
  bool exposed = false;
  bool dragging = false;
  double last_x = 0.0;
  double last_y = 0.0;
};

Glfw::Glfw() {
  glfwSetErrorCallback(on_glfw_error);
  if (glfwInit() != GLFW_TRUE) {
    throw WindowError("cannot open a window: " + glfw_error_or("glfwInit failed") +
                      " (fcomb view needs a display; headless: xvfb-run -a fcomb view ...)");
  }
  if (glfwVulkanSupported() != GLFW_TRUE) {
    glfwTerminate();
    throw WindowError("cannot open a window: GLFW finds no Vulkan loader or no surface extension (" +
                      glfw_error_or("glfwVulkanSupported") + ")");
  }
}

Glfw::~Glfw() { glfwTerminate(); }

std::vector<std::string> Glfw::required_instance_extensions() {
  uint32_t count = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&count);
  if (names == nullptr) {
    throw WindowError("cannot open a window: no Vulkan surface extensions for this window system (" +
                      glfw_error_or("glfwGetRequiredInstanceExtensions") + ")");
  }
  return {names, names + count};
}

Window::Window(uint32_t width, uint32_t height, const std::string& title) : state_(std::make_unique<State>()) {
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);  // Vulkan draws; no GL context
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  window_ = glfwCreateWindow(static_cast<int>(width), static_cast<int>(height), title.c_str(), nullptr, nullptr);
  if (window_ == nullptr) throw WindowError("cannot create the window: " + glfw_error_or("glfwCreateWindow failed"));
  glfwSetWindowUserPointer(window_, state_.get());
  glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int /*scancode*/, int action, int /*mods*/) {
    if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
    if (const auto k = key_for(key)) {
      static_cast<State*>(glfwGetWindowUserPointer(w))->events.push_back({InputEvent::Type::key, *k});
    }
  });
  glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int action, int /*mods*/) {
    if (button != GLFW_MOUSE_BUTTON_LEFT) return;
    auto* s = static_cast<State*>(glfwGetWindowUserPointer(w));
    // The drag starts at the last reported cursor position, not glfwGetCursorPos: that asks the server for the
    // pointer's position now, which is already past motion events still queued (fast or synthetic input).
    s->dragging = action == GLFW_PRESS;
  });
  glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) {
    auto* s = static_cast<State*>(glfwGetWindowUserPointer(w));
    if (s->dragging) {
      // Consecutive moves of one drag merge: one re-render covers them all.
      if (!s->events.empty() && s->events.back().type == InputEvent::Type::drag) {
        s->events.back().dx += x - s->last_x;
        s->events.back().dy += y - s->last_y;
      } else {
        s->events.push_back({InputEvent::Type::drag, Key::quit, x - s->last_x, y - s->last_y});
      }
    }
    s->last_x = x;
    s->last_y = y;
  });
  glfwSetScrollCallback(window_, [](GLFWwindow* w, double /*x*/, double y) {
    static_cast<State*>(glfwGetWindowUserPointer(w))->events.push_back({InputEvent::Type::scroll, Key::quit, 0.0, y});
  });
  glfwSetFramebufferSizeCallback(
      window_, [](GLFWwindow* w, int, int) { static_cast<State*>(glfwGetWindowUserPointer(w))->resized = true; });
  glfwSetWindowRefreshCallback(window_,
                               [](GLFWwindow* w) { static_cast<State*>(glfwGetWindowUserPointer(w))->exposed = true; });
}

Window::~Window() {
  if (window_ != nullptr) glfwDestroyWindow(window_);
}

vk::Surface Window::create_surface(const vk::Instance& instance) const {
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  const VkResult r = glfwCreateWindowSurface(instance.handle(), window_, nullptr, &surface);
  if (r != VK_SUCCESS) {
    throw WindowError("cannot create a Vulkan surface for the window: " + vk::result_name(r) + " (" +
                      glfw_error_or("glfwCreateWindowSurface") + ")");
  }
  return vk::Surface(instance, surface);
}

bool Window::should_close() const { return glfwWindowShouldClose(window_) == GLFW_TRUE; }

void Window::set_title(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }

VkExtent2D Window::framebuffer_size() const {
  int w = 0;
  int h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return {static_cast<uint32_t>(std::max(w, 0)), static_cast<uint32_t>(std::max(h, 0))};
}

void Window::wait_events() const { glfwWaitEvents(); }
void Window::poll_events() const { glfwPollEvents(); }

std::vector<InputEvent> Window::take_events() { return std::exchange(state_->events, {}); }
bool Window::take_resized() { return std::exchange(state_->resized, false); }
bool Window::take_exposed() { return std::exchange(state_->exposed, false); }

}  // namespace fcomb::view
