// `fcomb export-brdf`: Disney BRDF Explorer files for the polynomial lobes, n as a slider, coefficients computed
// in the exported GLSL (host/export/brdf_export.hpp).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "cli/output_files.hpp"
#include "export/brdf_export.hpp"
#include "models/domain.hpp"
#include "models/model.hpp"

namespace fcomb::cli {
namespace {

struct ExportBrdfOptions {
  std::string out;
  std::vector<std::string> models;  // empty or "all": every exportable model
  brdf::ExportOptions brdf;
};

int run(const ExportBrdfOptions& o) {
  std::vector<Model> models;
  bool all = o.models.empty();
  for (const auto& name : o.models) {
    if (name == "all") {
      all = true;
      continue;
    }
    const auto m = parse_model(name);
    if (!m || !brdf::is_exportable(*m)) {
      throw DomainError(fmt::format("export-brdf: --model must be f_kv, f_kub, f_kub2, f_comb, f_comb_minimax or "
                                    "all, not '{}'",
                                    name));
    }
    models.push_back(*m);
  }
  if (all) models.assign(brdf::exportable_models().begin(), brdf::exportable_models().end());
  // Everything is generated (and every option checked) before the first file is written.
  std::vector<std::pair<std::filesystem::path, std::string>> files;
  for (Model m : models) files.emplace_back(std::filesystem::path(o.out) / brdf::file_name(m), brdf::file_text(m, o.brdf));
  for (const auto& [path, text] : files) {
    write_file_atomically(path, text);
    fmt::print("{}\n", path.string());
  }
  return kExitOk;
}

}  // namespace

Command add_export_brdf_command(CLI::App& app) {
  auto o = std::make_shared<ExportBrdfOptions>();
  CLI::App* sub = app.add_subcommand("export-brdf", "write Disney BRDF Explorer .brdf files (n as a slider)");
  sub->add_option("--out", o->out, "folder for fcomb_<model>.brdf")->required();
  sub->add_option("--model", o->models, "f_kv | f_kub | f_kub2 | f_comb | f_comb_minimax | all (repeatable; default all)");
  sub->add_option("--n-max", o->brdf.n_max, "upper end of the n slider (default 1000, at most 10000)");
  sub->add_option("--n-default", o->brdf.n_default, "the n slider's default (default 80)");
  return [o] { return run(*o); };
}

}  // namespace fcomb::cli
