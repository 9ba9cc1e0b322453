#ifndef FCOMB_GLSL
#define FCOMB_GLSL
// Everything in fcomb's float32 pack (the float16 path is fcomb/f16.glsl, included separately because it needs an
// extension). Library GLSL: no #version, no bindings; include guards make every file idempotent.
#include "specular.glsl"
#include "f_pieces.glsl"  // its own block (FcombPieces), so not in fcomb_specular
#endif  // FCOMB_GLSL
