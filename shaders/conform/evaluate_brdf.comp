#version 450
// Conformance kernel for the physically based BRDFs (Cook-Torrance, Low ABC): results[l * tuple_count + i] =
// fcomb_brdf_specular_cosines(model, tuples[i], lobes[l].cubic). tuples[i] = (N.L, N.V, N.H, V.H) from unit vectors
// (host/conform/grid.cpp, brdf_tuples); lobes[l].cubic = (alpha^2, F0, -, -) or (A, B, C, F0). Same bindings and
// push constants as evaluate.comp, so the harness runs it on the same code path; constant_id 0 is the model id.
#extension GL_GOOGLE_include_directive : require
#include "fcomb/brdf.glsl"

layout(constant_id = 0) const int FCOMB_MODEL = FCOMB_MODEL_COOK_TORRANCE;
layout(local_size_x_id = 1) in;

layout(std430, binding = 0) readonly buffer Tuples { vec4 tuples[]; };
layout(std430, binding = 1) readonly buffer Lobes { FcombLobe lobes[]; };
layout(std430, binding = 2) writeonly buffer Results { float results[]; };
layout(push_constant) uniform Grid {
  uint tuple_count;
  uint lobe_count;
} grid;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= grid.tuple_count * grid.lobe_count) return;
  uint ti = i % grid.tuple_count, li = i / grid.tuple_count;
  vec4 k = tuples[ti];
  results[i] = fcomb_brdf_specular_cosines(FCOMB_MODEL, k.x, k.y, k.z, k.w, lobes[li].cubic);
}
