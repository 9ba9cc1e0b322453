// Build step: compile the GLSL that `fcomb export-brdf` writes, for every model and coefficient / junction source,
// as BRDF Explorer compiles it (its templates are #version 410 core, and the shader text goes into the vertex and
// the fragment shader; uniforms injected float, then bool), with glslangValidator in desktop GL mode (no -V). The
// checked text is exactly shader_source's: the templates in shaders/export/ with their constants substituted.
//
// usage: fcomb_brdf_glsl_check GLSLANG_VALIDATOR DIR   (exit 0 all compile, 1 some did not, 2 bad usage)
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "export/brdf_export.hpp"

namespace {

using namespace fcomb;

std::vector<brdf::Source> sources(Model m) {
  std::vector<brdf::Source> out;
  for (CoeffSource s : {CoeffSource::exact, CoeffSource::paper_closed_form, CoeffSource::paper_fit}) {
    if (!supports_source(m, s)) continue;
    if (m != Model::f_comb) {
      out.push_back({s, std::nullopt});
      continue;
    }
    for (ConnectSource c : {ConnectSource::exact, ConnectSource::paper_precise, ConnectSource::paper_simplified}) {
      out.push_back({s, c});
    }
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    fmt::print(stderr, "usage: fcomb_brdf_glsl_check GLSLANG_VALIDATOR DIR\n");
    return 2;
  }
  const std::string glslang = argv[1];
  const std::filesystem::path dir = argv[2];
  std::filesystem::create_directories(dir);
  const std::string call =
      "BRDF(normalize(vec3(0.3, 0.2, 1.0)), vec3(0.0, 0.0, 1.0), vec3(0.0, 0.0, 1.0), vec3(1.0, 0.0, 0.0), "
      "vec3(0.0, 1.0, 0.0))";
  int failures = 0, compiled = 0;
  for (Model m : brdf::exportable_models()) {
    for (const auto& source : sources(m)) {
      brdf::ExportOptions options;
      options.source = source;
      const auto params = brdf::parameters(m, options);
      std::string uniforms;
      for (const char* type : {"float", "bool"}) {
        for (const auto& p : params) {
          if (p.type == type) uniforms += fmt::format("uniform {} {};\n", p.type, p.name);
        }
      }
      const std::string shader = brdf::shader_source(m, source);
      const std::string stem = brdf::file_name(m, source);
      const std::string frag = fmt::format(
          "#version 410\n{}\n{}\nout vec4 fragColor;\nvoid main() {{ fragColor = "
          "vec4({}, 1.0); }}\n",
          uniforms, shader, call);
      const std::string vert = fmt::format(
          "#version 410\n{}\n{}\nin vec3 position;\nout vec3 lit;\nvoid main() {{ "
          "lit = {}; gl_Position = vec4(position, 1.0); }}\n",
          uniforms, shader, call);
      for (const auto& [ext, text] : {std::pair{"frag", frag}, std::pair{"vert", vert}}) {
        const auto path = dir / fmt::format("{}.{}", stem, ext);
        std::ofstream(path) << text;
        const auto log = dir / fmt::format("{}.{}.log", stem, ext);
        const std::string cmd = fmt::format("\"{}\" \"{}\" > \"{}\" 2>&1", glslang, path.string(), log.string());
        ++compiled;
        if (std::system(cmd.c_str()) != 0) {
          ++failures;
          std::ifstream in(log);
          fmt::print(stderr, "{}: GLSL 410 does not compile ({}):\n{}\n", path.string(), cmd,
                     std::string(std::istreambuf_iterator<char>(in), {}));
        }
      }
    }
  }
  fmt::print("export-brdf GLSL: {} shaders compiled as #version 410, {} failed\n", compiled, failures);
  return failures == 0 ? 0 : 1;
}
