// `fcomb coeffs`: the uniforms a shader gets for one material, in both cubic forms, with tail and junction (and
// the minimax F_COMB's fitted peak quadratic, falloff cubic, cuts and measured error), and the ready GPU block
// (struct FcombLobe, float32 as uploaded; gpu/lobe_block_json.hpp).
#include <cmath>
#include <memory>
#include <numbers>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "gpu/lobe_block_json.hpp"
#include "gpu/lobe_params.hpp"
#include "io/output_files.hpp"
#include "models/domain.hpp"
#include "models/lobe_variable.hpp"
#include "models/model.hpp"

namespace fcomb::cli {
namespace {

struct CoeffsOptions {
  double n = 0.0;
  std::vector<std::string> models;  // empty: every model with coefficients from this source
  std::string source = "exact";
  std::string connect_source;
  std::string json_path;
};

double degrees(double rad) { return rad * 180.0 / std::numbers::pi; }

nlohmann::json cubic_json(const CubicCoefficients& k) {
  const double c_tail = 1.0 - k.u_tail / k.n;
  return {{"paper_form", {{"A", k.A}, {"B", k.B}, {"C", k.C}}},
          {"u_form", {{"b0", k.b[0]}, {"b1", k.b[1]}, {"b2", k.b[2]}, {"b3", k.b[3]}}},
          {"u_tail", k.u_tail},
          {"cos_tail", c_tail},
          {"tail_angle_deg", degrees(angle_from_u(k.u_tail, k.n))}};
}

void print_cubic(const CubicCoefficients& k) {
  fmt::print("  paper form  A = {:.17g}  B = {:.17g}  C = {:.17g}\n", k.A, k.B, k.C);
  fmt::print("  u form      b0 = {:.17g}  b1 = {:.17g}  b2 = {:.17g}  b3 = {:.17g}   (u = n (1 - c))\n", k.b[0], k.b[1],
             k.b[2], k.b[3]);
  fmt::print("  tail        u_tail = {:.17g}  (c = {:.9f}, {:.4f} deg; 0 beyond)\n", k.u_tail, 1.0 - k.u_tail / k.n,
             degrees(angle_from_u(k.u_tail, k.n)));
}

// The minimax F_COMB (models/f_comb_minimax.hpp): q for u <= u_junction, the cubic b up to u_tail, 0 beyond.
nlohmann::json minimax_json(const MinimaxFcomb& x) {
  return {{"q", {{"q0", x.q[0]}, {"a1", x.q[1]}, {"a2", x.q[2]}}},
          {"u_form", {{"b0", x.b[0]}, {"b1", x.b[1]}, {"b2", x.b[2]}, {"b3", x.b[3]}}},
          {"u_junction", x.u_junction},
          {"cos_junction", 1.0 - x.u_junction / x.n},
          {"u_tail", x.u_tail},
          {"cos_tail", 1.0 - x.u_tail / x.n},
          {"tail_angle_deg", degrees(angle_from_u(x.u_tail, x.n))},
          {"max_error", x.max_error},
          {"junction_jump", x.junction_jump},
          {"tail_jump", x.tail_jump}};
}

void print_minimax(const MinimaxFcomb& x) {
  fmt::print("  peak        q = 1 + a1 u + a2 u^2 for u <= u_junction = {:.17g}  (c = {:.9f})\n", x.u_junction,
             1.0 - x.u_junction / x.n);
  fmt::print("              a1 = {:.17g}  a2 = {:.17g}\n", x.q[1], x.q[2]);
  fmt::print("  falloff     b0 = {:.17g}  b1 = {:.17g}  b2 = {:.17g}  b3 = {:.17g}   (u = n (1 - c))\n", x.b[0], x.b[1],
             x.b[2], x.b[3]);
  fmt::print("  tail        u_tail = {:.17g}  (c = {:.9f}, {:.4f} deg; 0 beyond)\n", x.u_tail, 1.0 - x.u_tail / x.n,
             degrees(angle_from_u(x.u_tail, x.n)));
  fmt::print("  error       max |F - c^n| = {:.6g}  junction jump = {:.6g}  tail jump = {:.6g}\n", x.max_error,
             x.junction_jump, x.tail_jump);
}

// The block as the shader reads it (struct FcombLobe), float32 as uploaded: what an integrator copies.
void print_gpu_block(const ModelInstance& m) {
  const gpu::LobeParams p = gpu::lobe_params(m);
  auto vec4 = [](const float(&v)[4]) {
    return fmt::format("vec4({:.9g}, {:.9g}, {:.9g}, {:.9g})", v[0], v[1], v[2], v[3]);
  };
  fmt::print("  GPU block   FcombLobe(cubic = {}, epicenter = {}, shape = {}), model id {}\n", vec4(p.cubic),
             vec4(p.epicenter), vec4(p.shape), gpu::glsl_model_id(m.model()));
}

int run(const CoeffsOptions& o) {
  const auto source = parse_coeff_source(o.source);
  if (!source) throw DomainError("--source must be exact, paper_closed_form or paper_fit, not '" + o.source + "'");
  std::optional<ConnectSource> connect;
  if (!o.connect_source.empty()) {
    connect = parse_connect_source(o.connect_source);
    if (!connect) {
      throw DomainError("--connect-source must be exact, paper_precise or paper_simplified, not '" + o.connect_source +
                        "'");
    }
  }
  std::vector<Model> models;
  if (o.models.empty()) {
    for (Model m : kAllModels) {
      if (has_coefficients(m) && supports_source(m, *source)) models.push_back(m);
    }
  }
  for (const auto& name : o.models) {
    const auto m = parse_model(name);
    if (!m) throw DomainError("unknown model '" + name + "'");
    if (!has_coefficients(*m)) throw DomainError("model " + name + " has no host coefficients (only n)");
    models.push_back(*m);
  }
  // The --json is staged now: an unwritable one fails before the work, not after it (io::StagedOutputs).
  io::StagedOutputs outputs;
  if (!o.json_path.empty()) outputs.stage(o.json_path);
  nlohmann::json out = {{"n", o.n}, {"source", to_string(*source)}, {"models", nlohmann::json::object()}};
  for (Model m : models) {
    const ModelInstance inst(m, o.n, *source, connect);
    fmt::print("{} n = {} source = {}\n", to_string(m), o.n, to_string(*source));
    nlohmann::json j;
    if (const auto* k = inst.cubic()) {
      print_cubic(*k);
      j = cubic_json(*k);
    } else if (const auto* p = inst.comb()) {
      const double angle = angle_from_u(p->u_connect, p->n);
      fmt::print(
          "  F_KV for u <= u_connect = {:.17g}  (connect = {:.9f} rad = {:.4f} deg, cos = {:.9f}; "
          "connect source {})\n",
          p->u_connect, angle, degrees(angle), 1.0 - p->u_connect / p->n, to_string(p->connect_source));
      fmt::print("  F_KUB2 beyond:\n");
      print_cubic(p->kub2);
      j = {{"u_connect", p->u_connect},
           {"connect_rad", angle},
           {"cos_connect", 1.0 - p->u_connect / p->n},
           {"connect_source", to_string(p->connect_source)},
           {"f_kv_slope", 0.786},
           {"f_kub2", cubic_json(p->kub2)}};
    } else if (const auto* x = inst.minimax()) {
      print_minimax(*x);
      j = minimax_json(*x);
    }
    print_gpu_block(inst);
    j["gpu_block"] = gpu::lobe_block_json(inst);
    out["models"][std::string(to_string(m))] = j;
  }
  if (!o.json_path.empty()) outputs.write(o.json_path, out.dump(2) + "\n");
  outputs.commit();
  return kExitOk;
}

}  // namespace

Command add_coeffs_command(CLI::App& app) {
  auto o = std::make_shared<CoeffsOptions>();
  CLI::App* sub = app.add_subcommand("coeffs", "print the host-computed coefficients of one material");
  sub->add_option("--n", o->n, "shininess n")->required();
  sub->add_option("--model", o->models,
                  "f_kub, f_kub2, f_comb, f_comb_minimax (repeatable; default: all that --source has)");
  sub->add_option("--source", o->source, "exact | paper_closed_form | paper_fit (default exact)");
  sub->add_option("--connect-source", o->connect_source,
                  "F_COMB junction: exact | paper_precise | paper_simplified (default: matches --source)");
  sub->add_option("--json", o->json_path, "also write the coefficients as JSON to this path");
  return [o] { return run(*o); };
}

}  // namespace fcomb::cli
