#include "gpu/lobe_params.hpp"

#include "models/f_kv.hpp"

namespace fcomb::gpu {
namespace {

void put(float (&dst)[4], double a, double b, double c, double d) {
  dst[0] = static_cast<float>(a);
  dst[1] = static_cast<float>(b);
  dst[2] = static_cast<float>(c);
  dst[3] = static_cast<float>(d);
}

}  // namespace

LobeParams lobe_params(const ModelInstance& m) {
  LobeParams p{};
  const double n = m.n();
  put(p.epicenter, 1.0, -(kFkvSlope + 1.0 / n), kFkvSlope / n, 0.0);
  put(p.shape, n, n, -1.0, 0.0);
  if (const auto* k = m.cubic()) {
    put(p.cubic, k->b[0], k->b[1], k->b[2], k->b[3]);
    put(p.shape, n, k->u_tail, -1.0, 0.0);
  } else if (const auto* x = m.minimax()) {
    put(p.epicenter, x->q[0], x->q[1], x->q[2], 0.0);
    put(p.cubic, x->b[0], x->b[1], x->b[2], x->b[3]);
    put(p.shape, n, x->u_tail, x->u_junction, 0.0);
  } else if (const auto* c = m.comb()) {
    put(p.cubic, c->kub2.b[0], c->kub2.b[1], c->kub2.b[2], c->kub2.b[3]);
    put(p.shape, n, c->kub2.u_tail, c->u_connect, 0.0);
  }
  return p;
}

}  // namespace fcomb::gpu
