// An engine's host side of fcomb (docs/engine-integration.md quotes this file): coefficients for one material,
// the std140 block the shader reads, the specialization constant that picks the model, and the error contract.
#include <array>
#include <cstdio>
#include <cstring>

#include <fcomb/gpu/lobe_params.hpp>    // fcomb::gpu::LobeParams, lobe_params, glsl_model_id
#include <fcomb/gpu/pieces_params.hpp>  // fcomb::gpu::PiecesParams, pieces_params (and fit_cubic_pieces)
#include <fcomb/models/domain.hpp>      // fcomb::DomainError
#include <fcomb/models/model.hpp>       // fcomb::ModelInstance, Model, to_string, parse_model

int main() {
  // F_COMB at n = 80 with exact coefficients (the default source); a few microseconds, once per material.
  const auto model = fcomb::parse_model("f_comb");
  if (!model) return 1;
  const fcomb::ModelInstance comb(*model, 80.0);
  const fcomb::gpu::LobeParams block = fcomb::gpu::lobe_params(comb);

  // The uniform buffer: `layout(std140) uniform Materials { FcombLobe lobes[16]; }` is 16 * 48 bytes.
  std::array<fcomb::gpu::LobeParams, 16> materials{};
  materials[3] = block;
  unsigned char ubo[sizeof(materials)];
  std::memcpy(ubo, materials.data(), sizeof(ubo));
  static_assert(sizeof(ubo) == 16 * 48);

  // The specialization constant FCOMB_MODEL (constant_id 0) of the pipeline that shades this material.
  const int spec_constant = fcomb::gpu::glsl_model_id(comb.model());

  std::printf("%s n = %g (FCOMB_MODEL = %d)\n", std::string(fcomb::to_string(comb.model())).c_str(), comb.n(),
              spec_constant);
  std::printf("  cubic     = %.9g %.9g %.9g %.9g\n", block.cubic[0], block.cubic[1], block.cubic[2], block.cubic[3]);
  std::printf("  epicenter = %.9g %.9g %.9g %.9g\n", block.epicenter[0], block.epicenter[1], block.epicenter[2],
              block.epicenter[3]);
  std::printf("  shape     = %.9g %.9g %.9g %.9g   (n, u_tail, u_connect, 0)\n", block.shape[0], block.shape[1],
              block.shape[2], block.shape[3]);
  std::printf("  F(1) = %.6f  F(cos 5 deg) = %.6f  (host double reference)\n", comb(1.0), comb(0.99619469809));

  // Invalid shininess is an exception, never a silent coefficient.
  try {
    const fcomb::ModelInstance bad(fcomb::Model::f_comb, 0.0);
    std::printf("n = 0 was accepted\n");
    return 1;
  } catch (const fcomb::DomainError& e) {
    std::printf("  n = 0 -> fcomb::DomainError: %s\n", e.what());
  }
  // F_PIECES (pieces.comp): its own 144-byte block, `uniform PiecesMaterials { FcombPieces pieces[16]; }`.
  const fcomb::CubicPieces fit = fcomb::fit_cubic_pieces(80.0, 1e-3);
  const fcomb::gpu::PiecesParams pieces = fcomb::gpu::pieces_params(fit);
  static_assert(sizeof(std::array<fcomb::gpu::PiecesParams, 16>) == 16 * 144);
  std::printf("f_pieces n = 80: k = %d, max error %.2g, shape = %.9g %.9g %.9g %.9g   (n, u_tail, k/u_tail, k)\n",
              fit.k, fit.max_error, pieces.shape[0], pieces.shape[1], pieces.shape[2], pieces.shape[3]);
  const bool ok = block.shape[0] == 80.0f && spec_constant == 7 && comb(1.0) == 1.0 && block.shape[2] > 0.0f &&
                  fit.max_error <= 1e-3 && pieces.shape[3] == static_cast<float>(fit.k);
  std::printf(ok ? "consumer: ok\n" : "consumer: unexpected values\n");
  return ok ? 0 : 1;
}
