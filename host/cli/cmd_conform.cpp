// `fcomb conform`: every model on the GPU against its double-precision reference; exit 1 on any failure.
#include <cstdio>
#include <memory>

#include <fmt/format.h>

#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "io/output_files.hpp"
#include "cli/vulkan_session.hpp"
#include "conform/harness.hpp"
#include "conform/report.hpp"
#include "models/domain.hpp"

namespace fcomb::cli {
namespace {

struct ConformCliOptions {
  std::string device;
  std::string json_path;
  std::string source = "exact";
  std::vector<std::string> variants;
  std::size_t cosines = 4096;
  std::size_t shininess = 64;
  std::size_t worst = 5;
  bool validation = false;
};

int run(const ConformCliOptions& o) {
  conform::ConformOptions opt;
  const auto source = parse_coeff_source(o.source);
  if (!source) throw DomainError("--source must be exact, paper_closed_form or paper_fit, not '" + o.source + "'");
  opt.source = *source;
  opt.variants = o.variants;
  opt.cosine_count = o.cosines;
  opt.shininess_count = o.shininess;
  opt.worst = o.worst;
  for (const auto& name : o.variants) {
    if (!conform::find_variant(name, true)) throw DomainError("unknown variant '" + name + "'");
  }
  if (o.cosines < 2 || o.shininess < 2 || o.cosines > (std::size_t{1} << 26) / o.shininess) {
    throw DomainError("--cosines and --shininess must be >= 2 with at most 2^26 pairs");
  }
  // The --json is staged now: an unwritable one fails before the work, not after it (io::StagedOutputs).
  io::StagedOutputs outputs;
  if (!o.json_path.empty()) outputs.stage(o.json_path);
  VulkanSession session = open_session(o.device, o.validation);
  std::fprintf(stderr, "fcomb conform: running on %s\n", session.device->info().name.c_str());
  const conform::ConformReport report = conform::run_conformance(*session.device, opt);
  std::fputs(conform::summary_table(report).c_str(), stdout);
  std::fputs("\nApproximation error of the GPU results against exact c^n:\n\n", stdout);
  std::fputs(conform::approximation_table(report).c_str(), stdout);
  const std::string worst = conform::worst_offenders(report);
  if (!worst.empty()) std::fputs(("\n" + worst).c_str(), stdout);
  session.device->wait_idle();
  const std::size_t messages = session.validation_messages();
  if (o.validation) std::printf("\nvalidation messages: %zu\n", messages);
  auto j = conform::to_json(report);
  j["validation"] = o.validation;
  j["validation_messages"] = messages;
  j["loader_notices"] = session.loader_notices();
  if (!o.json_path.empty()) outputs.write(o.json_path, j.dump(2) + "\n");
  outputs.commit();
  const bool ok = report.passed() && messages == 0;
  std::printf("\nconformance: %s\n", ok ? "PASS" : "FAIL");
  return ok ? kExitOk : kExitCheckFailed;
}

}  // namespace

Command add_conform_command(CLI::App& app) {
  auto o = std::make_shared<ConformCliOptions>();
  CLI::App* sub = app.add_subcommand("conform", "check every model on a Vulkan device against the CPU reference");
  sub->add_option("--device", o->device, "device: name substring, driver (llvmpipe, radv, ...), type or #index");
  sub->add_option("--json", o->json_path, "write the full report as JSON");
  sub->add_option("--source", o->source, "coefficient source for models that have it (default exact)");
  sub->add_option("--variant", o->variants, "variant to run (repeatable; default all), e.g. f_comb, f_comb_f16");
  sub->add_option("--cosines", o->cosines, "cosine samples (default 4096, plus the hard inputs)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--shininess", o->shininess, "shininess samples over [1, 10000] (default 64, plus the hard ones)")
      ->check(CLI::NonNegativeNumber);
  // CLI11 2.3 reads "-1" into a size_t by wrapping it to SIZE_MAX; the validator sees the text first.
  sub->add_option("--worst", o->worst, "offending inputs listed per variant (default 5)")
      ->check(CLI::NonNegativeNumber);
  sub->add_flag("--validation", o->validation, "enable the Vulkan validation layers; any message fails the run");
  return [o] { return run(*o); };
}

}  // namespace fcomb::cli
