// `fcomb export-brdf`: Disney BRDF Explorer files for the polynomial lobes, n as a slider, coefficients computed
// in the exported GLSL (host/export/brdf_export.hpp).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "io/output_files.hpp"
#include "export/brdf_export.hpp"
#include "models/domain.hpp"
#include "models/model.hpp"

namespace fcomb::cli {
namespace {

struct ExportBrdfOptions {
  std::string out;
  std::vector<std::string> models;  // empty or "all": every exportable model that has the source
  std::string source = "exact";
  std::string connect_source;  // empty: the source's own junction
  double n_max = 0.0;          // read only when given (the default depends on the source's range)
  bool n_max_given = false;
  brdf::ExportOptions brdf;
};

int run(ExportBrdfOptions o) {
  // The sources parse as in `fcomb coeffs`.
  const auto source = parse_coeff_source(o.source);
  if (!source) {
    throw DomainError("export-brdf: --source must be exact, paper_closed_form or paper_fit, not '" + o.source + "'");
  }
  o.brdf.source.coeffs = *source;
  if (!o.connect_source.empty()) {
    o.brdf.source.connect = parse_connect_source(o.connect_source);
    if (!o.brdf.source.connect) {
      throw DomainError("export-brdf: --connect-source must be exact, paper_precise or paper_simplified, not '" +
                        o.connect_source + "'");
    }
  }
  if (o.n_max_given) o.brdf.n_max = o.n_max;
  std::vector<Model> models;
  bool all = o.models.empty();
  for (const auto& name : o.models) {
    if (name == "all") {
      all = true;
      continue;
    }
    const auto m = parse_model(name);
    if (!m || !brdf::is_exportable(*m)) {
      throw DomainError(
          fmt::format("export-brdf: --model must be f_kv, f_kub, f_kub2, f_comb, f_comb_minimax or "
                      "all, not '{}'",
                      name));
    }
    models.push_back(*m);
  }
  // "all" means every model that has the source (as `coeffs` lists them); a model named explicitly without it is
  // bad input (brdf::file_text throws).
  if (all) {
    models.clear();
    for (Model m : brdf::exportable_models()) {
      if (supports_source(m, *source)) models.push_back(m);
    }
  }
  // Everything is generated (and every option checked) before the first file is written.
  std::vector<std::pair<std::filesystem::path, std::string>> files;
  for (Model m : models) {
    files.emplace_back(std::filesystem::path(o.out) / brdf::file_name(m, o.brdf.source), brdf::file_text(m, o.brdf));
  }
  io::StagedOutputs outputs;  // the set appears whole or not at all
  for (const auto& [path, text] : files) outputs.write(path, text);
  outputs.commit();
  for (const auto& [path, text] : files) fmt::print("{}\n", path.string());
  return kExitOk;
}

}  // namespace

Command add_export_brdf_command(CLI::App& app) {
  auto o = std::make_shared<ExportBrdfOptions>();
  CLI::App* sub = app.add_subcommand("export-brdf", "write Disney BRDF Explorer .brdf files (n as a slider)");
  sub->add_option("--out", o->out, "folder for fcomb_<model>.brdf")->required();
  sub->add_option("--model", o->models,
                  "f_kv | f_kub | f_kub2 | f_comb | f_comb_minimax | all (repeatable; default all)");
  sub->add_option("--source", o->source,
                  "exact | paper_closed_form | paper_fit (default exact; the paper's sources for n in [5, 256] "
                  "where its fits or junction formulas are used)");
  sub->add_option("--connect-source", o->connect_source,
                  "F_COMB junction: exact | paper_precise | paper_simplified (default: matches --source)");
  auto* n_max = sub->add_option("--n-max", o->n_max,
                                "upper end of the n slider (default 1000, or 256 for the paper's fits; at most 10000)");
  sub->add_option("--n-default", o->brdf.n_default, "the n slider's default (default 80)");
  return [o, n_max] {
    o->n_max_given = n_max->count() > 0;
    return run(*o);
  };
}

}  // namespace fcomb::cli
