#version 450
// F_PIECES in an engine (docs/engine-integration.md, "F_PIECES: its own block"): its own std140 block, filled by
// fcomb::gpu::pieces_params; both entry points.
#extension GL_GOOGLE_include_directive : require
#include "fcomb/f_pieces.glsl"

layout(local_size_x = 64) in;
layout(std140, binding = 0) uniform PiecesMaterials { FcombPieces pieces[16]; };
layout(std430, binding = 1) readonly buffer Cosines { vec4 inputs[]; };  // N.H, material index
layout(std430, binding = 2) writeonly buffer Results { vec2 results[]; };

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= uint(inputs.length())) return;
    float c = inputs[i].x;
    uint m = uint(inputs[i].y) & 15u;
    float by_value = fcomb_f_pieces(c, pieces[m]);
    int k = fcomb_f_pieces_index(c, pieces[m].shape);
    results[i] = vec2(by_value, fcomb_f_pieces_at(c, pieces[m].shape, k, pieces[m].coeff[k]));
}
