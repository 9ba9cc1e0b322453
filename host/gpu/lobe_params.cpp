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
  // Models without a shape read only shape.x = n; the F_KV epicenter is kept there so that every block of the
  // same n is the same bytes whatever reads it.
  put(p.epicenter, 1.0, -(kFkvSlope + 1.0 / n), kFkvSlope / n, 0.0);
  put(p.shape, n, n, -1.0, 0.0);
  if (const LobeShape* s = m.shape()) {
    if (s->has_head()) put(p.epicenter, s->head[0], s->head[1], s->head[2], s->head[3]);
    if (s->c_factored) {
      // F_COMB evaluates both sides as c q(u): the tail's quotient here, the head's (1, -0.786, 0) as well, so
      // the block reads as what the shader computes (which takes the head's from constants).
      const CQuotient tail = c_quotient(s->tail, n);
      put(p.cubic, tail.q[0], tail.q[1], tail.q[2], 0.0);
      put(p.epicenter, 1.0, -kFkvSlope, 0.0, 0.0);
    } else {
      put(p.cubic, s->tail[0], s->tail[1], s->tail[2], s->tail[3]);
    }
    put(p.shape, n, s->u_tail, s->u_junction, 0.0);
  }
  return p;
}

}  // namespace fcomb::gpu
