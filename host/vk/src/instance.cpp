#include "fcomb/vk/instance.hpp"

#include "fcomb/vk/error.hpp"
#include "enumerate.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace fcomb::vk {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

std::vector<VkLayerProperties> instance_layers() {
  return detail::enumerate<VkLayerProperties>(vkEnumerateInstanceLayerProperties, "vkEnumerateInstanceLayerProperties");
}

std::vector<VkExtensionProperties> instance_extensions(const char* layer) {
  return detail::enumerate<VkExtensionProperties>(vkEnumerateInstanceExtensionProperties,
                                                  "vkEnumerateInstanceExtensionProperties", layer);
}

using detail::has_extension;

const char* severity_name(VkDebugUtilsMessageSeverityFlagBitsEXT severity) {
  if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) return "ERROR";
  if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) return "WARNING";
  if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_INFO_BIT_EXT) return "INFO";
  return "VERBOSE";
}

// The loader's own messages (type GENERAL, id "Loader Message") are notices about the set-up, such as "Layer ...
// forced enabled due to env var" when VK_LOADER_LAYERS_ENABLE forces validation on: not findings of the
// validation or synchronisation layers, so they must not fail a validated run.
bool is_loader_notice(VkDebugUtilsMessageTypeFlagsEXT types, const char* id_name) {
  const bool general_only =
      (types & ~VkDebugUtilsMessageTypeFlagsEXT{VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT}) == 0;
  return general_only && id_name != nullptr && std::strcmp(id_name, "Loader Message") == 0;
}

VKAPI_ATTR VkBool32 VKAPI_CALL on_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                          VkDebugUtilsMessageTypeFlagsEXT types,
                                          const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  auto* log = static_cast<MessageLog*>(user);
  if (is_loader_notice(types, data->pMessageIdName)) {
    log->record_notice(data->pMessage);
  } else {
    log->record(severity, data->pMessageIdName, data->pMessage);
  }
  // VK_TRUE would make the layer skip the offending call, changing behaviour between validated and
  // unvalidated runs; the spec reserves it for layer development.
  return VK_FALSE;
}

VkDebugUtilsMessengerCreateInfoEXT messenger_info(MessageLog* log) {
  VkDebugUtilsMessengerCreateInfoEXT info{};
  info.sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT;
  info.messageSeverity =
      VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  info.pfnUserCallback = on_message;
  info.pUserData = log;
  return info;
}

}  // namespace

std::size_t MessageLog::warning_count() const {
  std::lock_guard lock(mutex_);
  return warnings_;
}

std::size_t MessageLog::error_count() const {
  std::lock_guard lock(mutex_);
  return errors_;
}

std::size_t MessageLog::count() const {
  std::lock_guard lock(mutex_);
  return warnings_ + errors_;
}

std::vector<ValidationMessage> MessageLog::messages() const {
  std::lock_guard lock(mutex_);
  return messages_;
}

std::string MessageLog::summary() const {
  std::lock_guard lock(mutex_);
  std::string out;
  for (const auto& m : messages_) {
    out += std::string(severity_name(m.severity)) + " [" + m.id_name + "] " + m.text + "\n";
  }
  return out;
}

void MessageLog::clear() {
  std::lock_guard lock(mutex_);
  warnings_ = 0;
  errors_ = 0;
  messages_.clear();
}

void MessageLog::record(VkDebugUtilsMessageSeverityFlagBitsEXT severity, const char* id_name, const char* text) {
  // The layer may call from any thread that makes Vulkan calls.
  std::lock_guard lock(mutex_);
  if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) {
    ++errors_;
  } else if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) {
    ++warnings_;
  } else {
    return;
  }
  messages_.push_back({severity, id_name ? id_name : "", text ? text : ""});
  if (print) {
    std::fprintf(stderr, "[vulkan %s] %s\n", severity_name(severity), text ? text : "");
  }
}

void MessageLog::record_notice(const char* text) {
  std::lock_guard lock(mutex_);
  notices_.emplace_back(text ? text : "");
  if (print) std::fprintf(stderr, "[vulkan loader notice] %s\n", text ? text : "");
}

std::vector<std::string> MessageLog::notices() const {
  std::lock_guard lock(mutex_);
  return notices_;
}

bool validation_layer_available() {
  const auto layers = instance_layers();
  return std::any_of(layers.begin(), layers.end(),
                     [](const VkLayerProperties& l) { return std::strcmp(l.layerName, kValidationLayer) == 0; });
}

std::string version_string(uint32_t version) {
  return std::to_string(VK_API_VERSION_MAJOR(version)) + "." + std::to_string(VK_API_VERSION_MINOR(version)) + "." +
         std::to_string(VK_API_VERSION_PATCH(version));
}

Instance::Instance(const InstanceOptions& options)
    : log_(std::make_shared<MessageLog>()),
      validation_(options.validation),
      sync_validation_(options.validation && options.synchronization_validation) {
  log_->print = options.print_messages;
  if (options.synchronization_validation && !options.validation) {
    throw Error("Instance: synchronization validation requested without validation");
  }

  // vkEnumerateInstanceVersion is absent from 1.0 loaders; resolve it dynamically to report that clearly.
  auto enumerate_version =
      reinterpret_cast<PFN_vkEnumerateInstanceVersion>(vkGetInstanceProcAddr(nullptr, "vkEnumerateInstanceVersion"));
  uint32_t loader_version = VK_API_VERSION_1_0;
  if (enumerate_version != nullptr) {
    check(enumerate_version(&loader_version), "vkEnumerateInstanceVersion");
  }
  if (loader_version < VK_API_VERSION_1_1) {
    throw Error(
        "Instance: Vulkan loader supports only " + version_string(loader_version) + ", fcomb needs 1.1 or newer",
        VK_ERROR_INCOMPATIBLE_DRIVER);
  }
  api_version_ = std::min<uint32_t>(
      VK_MAKE_API_VERSION(0, VK_API_VERSION_MAJOR(loader_version), VK_API_VERSION_MINOR(loader_version), 0),
      VK_API_VERSION_1_3);

  std::vector<const char*> layers;
  std::vector<const char*> extensions;
  if (validation_) {
    if (!validation_layer_available()) {
      throw Error(
          "Instance: validation requested but VK_LAYER_KHRONOS_validation is not installed "
          "(Debian: apt install vulkan-validationlayers)",
          VK_ERROR_LAYER_NOT_PRESENT);
    }
    layers.push_back(kValidationLayer);
    const auto layer_exts = instance_extensions(kValidationLayer);
    const auto loader_exts = instance_extensions(nullptr);
    if (!has_extension(layer_exts, VK_EXT_DEBUG_UTILS_EXTENSION_NAME) &&
        !has_extension(loader_exts, VK_EXT_DEBUG_UTILS_EXTENSION_NAME)) {
      throw Error("Instance: validation requested but VK_EXT_debug_utils is unavailable",
                  VK_ERROR_EXTENSION_NOT_PRESENT);
    }
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    if (sync_validation_) {
      if (!has_extension(layer_exts, VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME)) {
        throw Error("Instance: synchronization validation needs VK_EXT_validation_features from the layer",
                    VK_ERROR_EXTENSION_NOT_PRESENT);
      }
      extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
    }
  }

  if (!options.extensions.empty()) {
    const auto loader_exts = instance_extensions(nullptr);
    for (const std::string& name : options.extensions) {
      if (!has_extension(loader_exts, name.c_str())) {
        throw Error("Instance: instance extension " + name + " is not available", VK_ERROR_EXTENSION_NOT_PRESENT);
      }
      if (std::none_of(extensions.begin(), extensions.end(), [&](const char* e) { return name == e; })) {
        extensions.push_back(name.c_str());
      }
    }
  }

  VkApplicationInfo app{};
  app.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO;
  app.pApplicationName = options.application_name;
  app.applicationVersion = 1;
  app.pEngineName = "fcomb";
  app.engineVersion = 1;
  app.apiVersion = api_version_;

  // Chained into VkInstanceCreateInfo so messages from vkCreateInstance/vkDestroyInstance are counted too.
  VkDebugUtilsMessengerCreateInfoEXT chained_messenger = messenger_info(log_.get());
  const VkValidationFeatureEnableEXT sync_feature = VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT;
  VkValidationFeaturesEXT features{};
  features.sType = VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT;
  features.enabledValidationFeatureCount = 1;
  features.pEnabledValidationFeatures = &sync_feature;
  if (sync_validation_) {
    chained_messenger.pNext = &features;
  }

  VkInstanceCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO;
  info.pNext = validation_ ? &chained_messenger : nullptr;
  info.pApplicationInfo = &app;
  info.enabledLayerCount = static_cast<uint32_t>(layers.size());
  info.ppEnabledLayerNames = layers.data();
  info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();

  VkInstance instance = VK_NULL_HANDLE;
  check(vkCreateInstance(&info, nullptr, &instance), "vkCreateInstance");
  instance_ = Handle<VkInstance, InstanceDeleter>(instance, InstanceDeleter{});

  if (validation_) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
    if (create == nullptr || destroy == nullptr) {
      throw Error("Instance: vkCreateDebugUtilsMessengerEXT not found", VK_ERROR_EXTENSION_NOT_PRESENT);
    }
    VkDebugUtilsMessengerCreateInfoEXT messenger = messenger_info(log_.get());
    VkDebugUtilsMessengerEXT handle = VK_NULL_HANDLE;
    check(create(instance, &messenger, nullptr, &handle), "vkCreateDebugUtilsMessengerEXT");
    messenger_ = Handle<VkDebugUtilsMessengerEXT, MessengerDeleter>(handle, MessengerDeleter{instance, destroy});
  }
}

Instance::~Instance() = default;

Instance& Instance::operator=(Instance&& other) noexcept {
  if (this != &other) {
    // The messenger must die before the instance that owns it; member-wise assignment would reverse that.
    messenger_.reset();
    instance_ = std::move(other.instance_);
    messenger_ = std::move(other.messenger_);
    log_ = std::move(other.log_);
    api_version_ = other.api_version_;
    validation_ = other.validation_;
    sync_validation_ = other.sync_validation_;
  }
  return *this;
}

std::vector<VkPhysicalDevice> Instance::physical_devices() const {
  return detail::enumerate<VkPhysicalDevice>(vkEnumeratePhysicalDevices, "vkEnumeratePhysicalDevices", handle());
}

}  // namespace fcomb::vk
