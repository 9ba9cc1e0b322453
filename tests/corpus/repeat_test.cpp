// Repeated runs in one process (issue 7): render and conform 50 times on one device, and create + use + destroy
// the whole Vulkan session 50 times, with the validation layers on. Object tracking reports every VkObject still
// alive at vkDestroyDevice / vkDestroyInstance as a validation error, so "zero messages after teardown" means no
// Vulkan object leaked; resident memory (/proc/self/statm) is sampled after a warm-up and at the end and must stay
// within a generous bound (a leaked 256x256 4x MSAA Renderer is ~6 MiB a round, 240 MiB over 40 rounds). No
// timing is asserted. The numbers are printed for the record.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>

#include "conform/harness.hpp"
#include "fcomb/vk/device.hpp"
#include "fcomb/vk/instance.hpp"
#include "render/frame_setup.hpp"
#include "render/renderer.hpp"
#include "scene/scene_loader.hpp"
#include "shading/shading_plan.hpp"
#include "test_scenes.hpp"

namespace fcomb {
namespace {

constexpr int kWarmup = 10;  // rounds before the baseline sample (allocator, driver caches)
#if defined(__SANITIZE_ADDRESS__)
// Under ASan freed blocks sit in its quarantine (256 MiB by default) before reuse, so RSS climbs for a while
// whatever the program does; LeakSanitizer at exit is the precise leak check there.
constexpr double kMaxGrowthMiB = 512.0;
#else
constexpr double kMaxGrowthMiB = 64.0;  // generous: measured growth is 2-10 MiB over 40 rounds
#endif
// 50 rounds; FCOMB_REPEAT_ROUNDS=N runs more (by hand, to see whether growth is linear or levels off).
const int kRounds = [] {
  const char* s = std::getenv("FCOMB_REPEAT_ROUNDS");
  const int n = s ? std::atoi(s) : 50;
  return n > kWarmup ? n : 50;
}();
constexpr uint32_t kSize = 256;

double rss_mib() {
  std::ifstream statm("/proc/self/statm");
  long pages_total = 0;
  long pages_resident = 0;
  statm >> pages_total >> pages_resident;
  return static_cast<double>(pages_resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

struct Session {
  std::unique_ptr<vk::Instance> instance;
  std::unique_ptr<vk::Device> device;
  std::shared_ptr<vk::MessageLog> log;
  Session() {
    vk::InstanceOptions io;
    io.validation = true;  // object tracking (leaks at destroy), parameter and state checks
    instance = std::make_unique<vk::Instance>(io);
    log = instance->shared_log();
    vk::DeviceOptions dopt;
    const char* s = std::getenv("FCOMB_VK_TEST_DEVICE");
    dopt.selector = s ? s : "";
    dopt.features.shader_float16 =
        vk::supported_features(*instance, vk::select_device(*instance, dopt.selector)).shader_float16;
    device = std::make_unique<vk::Device>(*instance, dopt);
  }
  // Destroys device then instance; returns the messages the teardown (and everything before it) produced.
  std::size_t close() {
    device.reset();
    instance.reset();
    return log->count();
  }
};

class Repeat : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("fcomb_repeat_test_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir_);
    render::test::SphereSceneDesc desc = render::test::standard_sphere();
    render::test::write_gltf(dir_ / "sphere.gltf", render::test::sphere_scene(desc));
  }
  void TearDown() override {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  // One full render of the scene file: load (the CLI's loader), plan, upload, draw, read back.
  static void render_once(const vk::Device& device, const std::filesystem::path& scene_path, const char* model) {
    const render::Scene scene = render::load_scene(scene_path);
    render::FrameOptions options;
    options.width = kSize;
    options.height = kSize;
    render::ShadingOptions shading;
    shading.default_model = *render::parse_shading_model(model);
    shading.force_model = true;
    const render::ShadingPlan plan = render::plan_shading(scene, shading);
    const render::PreparedFrame frame = render::prepare_frame(scene, options);
    render::Renderer renderer(device, scene, kSize, kSize, VK_SAMPLE_COUNT_4_BIT);
    const render::RenderOutput out = renderer.render(frame.settings, plan);
    ASSERT_EQ(out.image.non_finite_count(), 0u);
    ASSERT_EQ(out.image.rgba.size(), std::size_t{kSize} * kSize * 4);
  }
  static conform::ConformOptions small_conform() {
    conform::ConformOptions o;
    o.cosine_count = 256;
    o.shininess_count = 8;
    return o;  // every variant (float16 ones where the device has it)
  }
  static void report(const char* what, double base, double end) {
    std::printf(
        "repeat: %s: RSS after %d warm-up rounds %.1f MiB, after %d rounds %.1f MiB, growth %+.2f MiB "
        "(%.1f KiB/round)\n",
        what, kWarmup, base, kRounds, end, end - base, (end - base) * 1024.0 / (kRounds - kWarmup));
    std::fflush(stdout);
  }
  std::filesystem::path dir_;
};

TEST_F(Repeat, RenderAndConform50TimesOnOneDevice) {
  Session s;
  double base = 0.0;
  for (int i = 0; i < kRounds; ++i) {
    render_once(*s.device, dir_ / "sphere.gltf", i % 2 ? "f_comb" : "blinn_phong");
    const conform::ConformReport r = conform::run_conformance(*s.device, small_conform());
    ASSERT_TRUE(r.passed()) << "round " << i;
    ASSERT_EQ(s.log->count(), 0u) << "round " << i << ": " << s.log->summary();
    if (i + 1 == kWarmup) base = rss_mib();
  }
  const double end = rss_mib();
  report("render + conform on one device", base, end);
  EXPECT_LT(end - base, kMaxGrowthMiB);
  EXPECT_EQ(s.close(), 0u) << s.log->summary();  // object tracking: nothing alive at vkDestroyDevice
}

TEST_F(Repeat, WholeSession50Times) {
  double base = 0.0;
  for (int i = 0; i < kRounds; ++i) {
    Session s;
    render_once(*s.device, dir_ / "sphere.gltf", "f_comb");
    conform::ConformOptions o = small_conform();
    o.variants = {"f_comb", "blinn_phong"};
    ASSERT_TRUE(conform::run_conformance(*s.device, o).passed()) << "round " << i;
    const auto log = s.log;
    ASSERT_EQ(s.close(), 0u) << "round " << i << ": " << log->summary();
    if (i + 1 == kWarmup) base = rss_mib();
  }
  const double end = rss_mib();
  report("instance + device + render + conform, created and destroyed", base, end);
  EXPECT_LT(end - base, kMaxGrowthMiB);
}

}  // namespace
}  // namespace fcomb
