#include "gpu/pieces_params.hpp"

namespace fcomb::gpu {

PiecesParams pieces_params(const CubicPieces& p) {
  PiecesParams out{};
  out.shape[0] = static_cast<float>(p.n);
  out.shape[1] = static_cast<float>(p.u_tail);
  out.shape[2] = static_cast<float>(p.k / p.u_tail);
  out.shape[3] = static_cast<float>(p.k);
  for (int i = 0; i < p.k; ++i) {
    for (int j = 0; j < 4; ++j) {
      out.coeff[i][j] = static_cast<float>(p.t_coeff[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)]);
    }
  }
  return out;
}

}  // namespace fcomb::gpu
