// VkInstance with optional Khronos validation and a debug-utils message log; WSI (surface) extensions only when the
// caller names them, so headless commands never load a window system.
// Tests read the log to assert that a run produced zero validation warnings or errors.
#pragma once

#include "fcomb/vk/handle.hpp"

#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace fcomb::vk {

struct InstanceOptions {
  const char* application_name = "fcomb";
  // Enables VK_LAYER_KHRONOS_validation; throws if the layer is not installed.
  bool validation = false;
  // Synchronization validation (hazard tracking) through VK_EXT_validation_features, chosen over the
  // VK_LAYER_ENABLES environment variable so a test cannot silently run without it. The variable still
  // works for runs that leave this off. Needs validation.
  bool synchronization_validation = false;
  // Echo counted messages to stderr: an application messenger silences the layer's own printing.
  bool print_messages = true;
  // Further instance extensions the caller needs (the viewer: what glfwGetRequiredInstanceExtensions lists).
  // Throws Error naming the first one the loader does not offer.
  std::vector<std::string> extensions;
};

struct ValidationMessage {
  VkDebugUtilsMessageSeverityFlagBitsEXT severity;
  std::string id_name;  // e.g. "VUID-VkBufferCreateInfo-usage-requiredbitmask", may be empty
  std::string text;
};

// Shared with the debug-utils callback; held by shared_ptr so a test can still inspect it after the
// instance is gone (vkDestroyInstance itself reports leaked objects).
class MessageLog {
 public:
  std::size_t warning_count() const;
  std::size_t error_count() const;
  std::size_t count() const;  // warnings + errors
  std::vector<ValidationMessage> messages() const;
  std::string summary() const;  // one line per message, for assertion output
  void clear();

  void record(VkDebugUtilsMessageSeverityFlagBitsEXT severity, const char* id_name, const char* text);
  // The loader's notices (not counted above: they are not validation findings), e.g. a layer forced on by
  // VK_LOADER_LAYERS_ENABLE.
  void record_notice(const char* text);
  std::vector<std::string> notices() const;
  bool print = true;

 private:
  mutable std::mutex mutex_;
  std::size_t warnings_ = 0;
  std::size_t errors_ = 0;
  std::vector<ValidationMessage> messages_;
  std::vector<std::string> notices_;
};

class Instance {
 public:
  explicit Instance(const InstanceOptions& options = {});
  Instance(Instance&&) noexcept = default;
  Instance& operator=(Instance&& other) noexcept;
  ~Instance();

  VkInstance handle() const noexcept { return instance_.get(); }
  uint32_t api_version() const noexcept { return api_version_; }
  bool validation_enabled() const noexcept { return validation_; }
  bool synchronization_validation_enabled() const noexcept { return sync_validation_; }

  const MessageLog& log() const noexcept { return *log_; }
  MessageLog& log() noexcept { return *log_; }
  std::shared_ptr<MessageLog> shared_log() const noexcept { return log_; }
  std::size_t message_count() const { return log_->count(); }
  std::size_t loader_notice_count() const { return log_->notices().size(); }

  std::vector<VkPhysicalDevice> physical_devices() const;

 private:
  struct InstanceDeleter {
    void operator()(VkInstance instance) const noexcept { vkDestroyInstance(instance, nullptr); }
  };
  struct MessengerDeleter {
    VkInstance instance = VK_NULL_HANDLE;
    PFN_vkDestroyDebugUtilsMessengerEXT destroy = nullptr;
    void operator()(VkDebugUtilsMessengerEXT messenger) const noexcept { destroy(instance, messenger, nullptr); }
  };

  std::shared_ptr<MessageLog> log_;
  Handle<VkInstance, InstanceDeleter> instance_;
  Handle<VkDebugUtilsMessengerEXT, MessengerDeleter> messenger_;  // declared last: destroyed first
  uint32_t api_version_ = 0;
  bool validation_ = false;
  bool sync_validation_ = false;
};

// True when VK_LAYER_KHRONOS_validation is installed.
bool validation_layer_available();

std::string version_string(uint32_t version);  // "1.3.230"

}  // namespace fcomb::vk
