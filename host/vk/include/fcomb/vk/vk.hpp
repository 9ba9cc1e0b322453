// Umbrella header for the fcomb Vulkan layer (instance, device, buffers, images, compute and graphics pipelines,
// render passes, commands, queries, surfaces and swapchains).
// Include the individual headers in library code; this one is for tools and tests.
#pragma once

#include "fcomb/vk/buffer.hpp"
#include "fcomb/vk/commands.hpp"
#include "fcomb/vk/device.hpp"
#include "fcomb/vk/error.hpp"
#include "fcomb/vk/graphics_pipeline.hpp"
#include "fcomb/vk/handle.hpp"
#include "fcomb/vk/image.hpp"
#include "fcomb/vk/instance.hpp"
#include "fcomb/vk/physical_device.hpp"
#include "fcomb/vk/pipeline.hpp"
#include "fcomb/vk/queries.hpp"
#include "fcomb/vk/render_pass.hpp"
#include "fcomb/vk/semaphore.hpp"
#include "fcomb/vk/shader.hpp"
#include "fcomb/vk/surface.hpp"
#include "fcomb/vk/swapchain.hpp"
