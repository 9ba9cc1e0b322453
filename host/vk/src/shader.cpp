#include "fcomb/vk/shader.hpp"

#include "fcomb/vk/error.hpp"

#include <cstring>
#include <fstream>
#include <string>

namespace fcomb::vk {

void check_spirv(std::span<const uint32_t> words) {
  if (words.size() < 5) {  // the SPIR-V header alone is five words
    throw Error("SPIR-V: " + std::to_string(words.size()) + " words is shorter than the header");
  }
  if (words[0] != kSpirvMagic) {
    const bool swapped = words[0] == 0x03022307;
    throw Error(std::string("SPIR-V: bad magic number") + (swapped ? " (opposite byte order)" : ""));
  }
}

std::vector<uint32_t> spirv_from_bytes(std::span<const std::byte> bytes) {
  if (bytes.size() % 4 != 0) {
    throw Error("SPIR-V: size " + std::to_string(bytes.size()) + " bytes is not a multiple of 4");
  }
  std::vector<uint32_t> words(bytes.size() / 4);
  std::memcpy(words.data(), bytes.data(), bytes.size());
  check_spirv(words);
  return words;
}

std::vector<uint32_t> load_spirv(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) {
    throw Error("SPIR-V: cannot open '" + path.string() + "'");
  }
  const auto size = static_cast<std::size_t>(in.tellg());
  std::vector<std::byte> bytes(size);
  in.seekg(0);
  if (!in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size))) {
    throw Error("SPIR-V: cannot read '" + path.string() + "'");
  }
  try {
    return spirv_from_bytes(bytes);
  } catch (const Error& e) {
    throw Error(std::string(e.what()) + " in '" + path.string() + "'");
  }
}

ShaderModule::ShaderModule(const Device& device, std::span<const uint32_t> words) {
  check_spirv(words);
  VkShaderModuleCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO;
  info.codeSize = words.size_bytes();
  info.pCode = words.data();
  VkShaderModule module = VK_NULL_HANDLE;
  check(vkCreateShaderModule(device.handle(), &info, nullptr, &module), "vkCreateShaderModule");
  module_ = make_device_handle<VkShaderModule, vkDestroyShaderModule>(device.handle(), module);
}

ShaderModule::ShaderModule(const Device& device, const std::filesystem::path& spv_path)
    : ShaderModule(device, load_spirv(spv_path)) {}

}  // namespace fcomb::vk
