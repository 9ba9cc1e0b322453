#!/usr/bin/env bash
# Every library GLSL file compiles on its own, twice included (guards), for Vulkan GLSL 450 and for GLSL ES 3.10
# (float16 only for Vulkan), and none carries a #version or a binding.
set -u
glslc=$1
include=$2
. "$(dirname "$0")/../lib/checks.sh"
for f in "$include"/fcomb/*.glsl; do
  name=fcomb/$(basename "$f")
  if grep -nE '^\s*#\s*version|binding\s*=' "$f"; then fail "$name has #version or a binding"; fi
  ext=""
  [ "$(basename "$f")" = f16.glsl ] && ext="#extension GL_EXT_shader_explicit_arithmetic_types_float16 : require"
  printf '#version 450\n#extension GL_GOOGLE_include_directive : require\n%s\n#include "%s"\n#include "%s"\nlayout(local_size_x = 1) in;\nvoid main() {}\n' "$ext" "$name" "$name" >"$tmp/v.comp"
  check "$name (Vulkan GLSL 450)" "$glslc" --target-env=vulkan1.1 -I "$include" "$tmp/v.comp" -o "$tmp/v.spv"
  if [ -z "$ext" ]; then
    printf '#version 310 es\n#extension GL_GOOGLE_include_directive : require\nprecision highp float;\n#include "%s"\n#include "%s"\nlayout(local_size_x = 1) in;\nvoid main() {}\n' "$name" "$name" >"$tmp/e.comp"
    check "$name (GLSL ES 3.10)" "$glslc" --target-env=opengl -std=310es -I "$include" "$tmp/e.comp" -o "$tmp/e.spv"
  fi
done
finish "glsl library"
