// Shared by the renderer tests: a validated Vulkan instance + device on the test device (lavapipe under ctest),
// zero validation messages required at teardown, and one-call rendering of a scene file.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "fcomb/vk/device.hpp"
#include "fcomb/vk/instance.hpp"
#include "render/frame_setup.hpp"
#include "render/renderer.hpp"
#include "render/scene_loader.hpp"
#include "render/shading_plan.hpp"
#include "test_scenes.hpp"

namespace fcomb::render::test {

class RenderTest : public ::testing::Test {
protected:
    void SetUp() override {
        vk::InstanceOptions io;
        io.validation = true;
        io.synchronization_validation = true;
        instance.emplace(io);
        log = instance->shared_log();
        vk::DeviceOptions dopt;
        const char* s = std::getenv("FCOMB_VK_TEST_DEVICE");
        dopt.selector = s ? s : "";
        device.emplace(*instance, dopt);
        dir = std::filesystem::temp_directory_path() /
              ("fcomb_render_test_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        std::filesystem::create_directories(dir);
    }
    void TearDown() override {
        device.reset();
        instance.reset();
        EXPECT_EQ(log->count(), 0u) << log->summary();
        std::error_code ec;
        std::filesystem::remove_all(dir, ec);
    }

    // Writes the scene, loads it back through the real loader.
    Scene load(const SphereSceneDesc& desc, const char* name = "scene.gltf") {
        write_gltf(dir / name, sphere_scene(desc));
        return load_scene(dir / name);
    }

    struct Rendered {
        FloatImage image;
        PreparedFrame frame;
        ShadingPlan plan;
    };
    Rendered render(const Scene& scene, const std::string& model, uint32_t size, VkSampleCountFlagBits samples,
                    FrameOptions options = {}) {
        options.width = size;
        options.height = size;
        ShadingOptions shading;
        shading.default_model = *parse_shading_model(model);
        shading.force_model = true;
        Rendered r{{}, prepare_frame(scene, options), plan_shading(scene, shading)};
        Renderer renderer(*device, scene, size, size, samples);
        r.image = renderer.render(r.frame.settings, r.plan).image;
        return r;
    }

    std::optional<vk::Instance> instance;
    std::optional<vk::Device> device;
    std::shared_ptr<vk::MessageLog> log;
    std::filesystem::path dir;
};

}  // namespace fcomb::render::test
