#!/usr/bin/env bash
# The generated single files compile without any include path: fcomb.glsl as Vulkan GLSL 450, as GLSL ES 3.10
# (wrapped in a compute shader that declares #version and precision) and as GLSL ES 3.00 (a WebGL2 fragment shader),
# every library file alone as GLSL ES 3.00, GLSL ES 1.00 refused by the pack's own #error; fcomb_f16.glsl as Vulkan GLSL 450 with the
# float16 extension, and both together in one shader (the kept include guards). They hold no #version, #include
# or #extension, and every function of the library files.
# usage: check_single_file.sh GLSLANG_VALIDATOR fcomb.glsl fcomb_f16.glsl LIBRARY_INCLUDE_DIR [PYTHON]
set -u
glslang=$1
single=$2
single16=$3
library=$4
python=${5:-python3}
amalgamate="$(dirname "$0")/../../tools/amalgamate_glsl.py"
. "$(dirname "$0")/../lib/checks.sh"
for f in "$single" "$single16"; do
  if grep -nE '^\s*#\s*(version|include|extension)' "$f"; then fail "$f has #version, #include or #extension"; fi
done
# Every function defined in the library is in the single files.
for fn in $(grep -hoE '^(float|float16_t|vec4|FcombLobe16) fcomb_\w+' "$library"/fcomb/*.glsl | awk '{print $2}' | sort -u); do
  if ! grep -qE "^\S+ $fn\(" "$single" "$single16"; then fail "$fn missing from the single files"; fi
done

body='layout(local_size_x = 64) in;
layout(std140, binding = 0) uniform Materials { FcombLobe lobes[4]; };
layout(std430, binding = 1) buffer Data { float data[]; };
void main() {
  uint i = gl_GlobalInvocationID.x;
  FcombLobe l = lobes[i & 3u];
  float r = 0.0;
  for (int m = 0; m <= FCOMB_MODEL_F_COMB_MINIMAX; ++m) r += fcomb_specular(m, data[i], l);
  data[i] = r;
}'
{ printf '#version 450\n'; cat "$single"; printf '%s\n' "$body"; } >"$tmp/vk.comp"
check "fcomb.glsl as Vulkan GLSL 450" "$glslang" -V --target-env vulkan1.1 -o "$tmp/vk.spv" "$tmp/vk.comp"
{ printf '#version 310 es\nprecision highp float;\nprecision highp int;\n'; cat "$single"; printf '%s\n' "$body"; } >"$tmp/es.comp"
check "fcomb.glsl as GLSL ES 3.10" "$glslang" "$tmp/es.comp"
check "fcomb.glsl as GLSL ES 3.10 (SPIR-V)" "$glslang" -V -o "$tmp/es.spv" "$tmp/es.comp"

# GLSL ES 3.00 (WebGL2, three.js): no compute, no SSBOs, so a fragment shader with a std140 uniform block, every model
# through fcomb_specular, the per-pixel lobes and the microfacet terms; glslang type-checks every function body.
body300='layout(std140) uniform Materials { FcombLobe lobes[4]; };
uniform highp int model_count;
in highp float c;
in highp float n;
out highp vec4 colour;
void main() {
  FcombLobe l = lobes[model_count & 3];
  float r = fcomb_f_comb_minimax_pp(c, n) + fcomb_fast_pow(c, n);
  for (int m = 0; m <= FCOMB_MODEL_FAST_POW; ++m) r += fcomb_specular(m, c, l);
  colour = vec4(r);
}'
{ printf '#version 300 es\nprecision highp float;\nprecision highp int;\n'; cat "$single"; printf '%s\n' "$body300"; } >"$tmp/es300.frag"
check "fcomb.glsl as GLSL ES 3.00 (WebGL2)" "$glslang" -S frag "$tmp/es300.frag"
# Each library file alone, as GLSL ES 3.00, with its includes inlined by the pack's own amalgamator (glslang 11
# does not process GL_GOOGLE_include_directive for GLSL ES; a web engine assembles strings anyway). f16.glsl needs
# float16 arithmetic, which GLSL ES 3.00 does not have: the float16 path is Vulkan's only.
for f in "$library"/fcomb/*.glsl; do
  name=$(basename "$f")
  [ "$name" = f16.glsl ] && continue
  if ! "$python" "$amalgamate" --include-dir "$library" --output "$tmp/one_$name" "fcomb/$name"; then
    fail "fcomb/$name: amalgamation failed"
    continue
  fi
  { printf '#version 300 es\nprecision highp float;\nprecision highp int;\n'; cat "$tmp/one_$name"
    printf 'out highp vec4 colour;\nvoid main() { colour = vec4(0.0); }\n'; } >"$tmp/es300_$name.frag"
  check "fcomb/$name as GLSL ES 3.00" "$glslang" -S frag "$tmp/es300_$name.frag"
done
# GLSL ES 1.00 (no #version) is not supported, and says so first: the pack's own #error, before any other error.
{ printf 'precision highp float;\nprecision highp int;\n'; cat "$single"; printf 'void main() { gl_FragColor = vec4(0.0); }\n'; } >"$tmp/es100.frag"
"$glslang" -S frag "$tmp/es100.frag" >"$tmp/es100.log" 2>&1
first_error=$(grep -m1 'ERROR:' "$tmp/es100.log")
case "$first_error" in
  *"fcomb needs GLSL ES 3.00 or later"*) pass "GLSL ES 1.00 refused by the pack's #error first" ;;
  *) fail "GLSL ES 1.00: first error is not the pack's #error: ${first_error:-none (it compiled)}" ;;
esac

body16='layout(local_size_x = 64) in;
layout(std140, binding = 0) uniform Materials { FcombLobe lobes[4]; };
layout(std430, binding = 1) buffer Data { float data[]; };
void main() {
  uint i = gl_GlobalInvocationID.x;
  FcombLobe16 l = fcomb_lobe16(lobes[i & 3u]);
  data[i] = float(fcomb_f_comb_f16(float16_t(data[i]), l) + fcomb_f_kv_f16(float16_t(data[i]), l.shape.x));
}'
{ printf '#version 450\n#extension GL_EXT_shader_explicit_arithmetic_types_float16 : require\n'; cat "$single16"; printf '%s\n' "$body16"; } >"$tmp/f16.comp"
check "fcomb_f16.glsl as Vulkan GLSL 450" "$glslang" -V --target-env vulkan1.1 -o "$tmp/f16.spv" "$tmp/f16.comp"
{ printf '#version 450\n#extension GL_EXT_shader_explicit_arithmetic_types_float16 : require\n'; cat "$single" "$single16" "$single"; printf '%s\n' "$body16"; } >"$tmp/both.comp"
check "fcomb.glsl + fcomb_f16.glsl + fcomb.glsl in one shader" "$glslang" -V --target-env vulkan1.1 -o "$tmp/both.spv" "$tmp/both.comp"
finish "glsl single file"
