#!/usr/bin/env bash
# fcomb's GLSL survives SPIRV-Cross: a compute kernel with the model as a specialization constant is compiled to
# SPIR-V (glslc) and translated to HLSL (shader model 6.0), MSL and GLSL ES 3.10. Checks: every model function
# is in each output; the specialization constant becomes SPIRV_CROSS_CONSTANT_ID_0 (HLSL, ESSL: a macro with the
# default 7 = F_COMB) and [[function_constant(0)]] (MSL); the HLSL compiles (glslang's HLSL front end, with the
# default and with the constant overridden, since dxc is not packaged for Debian); the ESSL compiles. MSL has no
# compiler on Linux: translated, not compiled. The float16 kernel: MSL half, HLSL half with
# --hlsl-enable-16bit-types (shader model 6.2; glslang's HLSL front end rejects that output, so only the shader
# model 6.0 min16float form is compiled).
# usage: check_translate.sh GLSLC SPIRV_CROSS GLSLANG_VALIDATOR INCLUDE_DIR SOURCE_DIR
set -u
glslc=$1
cross=$2
glslang=$3
include=$4
src=$5
. "$(dirname "$0")/../lib/checks.sh"
contains() {  # contains FILE PATTERN...
  local f=$1
  shift
  for p in "$@"; do grep -qE -- "$p" "$f" || { echo "$f lacks $p"; return 1; }; done
}
functions=(fcomb_blinn_phong fcomb_phong fcomb_schlick fcomb_spherical_gaussian fcomb_f_kv fcomb_f_kub fcomb_f_kub2
           fcomb_f_comb fcomb_f_comb_fit fcomb_f_comb_minimax fcomb_specular fcomb_cubic_lobe)
defs=()
for f in "${functions[@]}"; do defs+=("float $f\("); done

check "glslc specular.comp" "$glslc" --target-env=vulkan1.1 -I "$include" -o "$tmp/s.spv" "$src/specular.comp"
check "glslc specular_f16.comp" "$glslc" --target-env=vulkan1.1 -I "$include" -o "$tmp/h.spv" "$src/specular_f16.comp"

check "spirv-cross --hlsl" "$cross" "$tmp/s.spv" --hlsl --shader-model 60 --output "$tmp/s.hlsl"
check "HLSL has the models and the constant" contains "$tmp/s.hlsl" "${defs[@]}" \
  "#define SPIRV_CROSS_CONSTANT_ID_0 7" "static const int FCOMB_MODEL = SPIRV_CROSS_CONSTANT_ID_0;"
check "HLSL compiles (glslangValidator -D)" "$glslang" -D -V -e main -S comp -o "$tmp/s.hlsl.spv" "$tmp/s.hlsl"
check "HLSL compiles with FCOMB_MODEL = 5" "$glslang" -D -V -e main -S comp -DSPIRV_CROSS_CONSTANT_ID_0=5 \
  -o "$tmp/s5.hlsl.spv" "$tmp/s.hlsl"

check "spirv-cross --msl" "$cross" "$tmp/s.spv" --msl --output "$tmp/s.metal"
check "MSL has the models and the function constant" contains "$tmp/s.metal" \
  "float fcomb_f_comb\(" "float fcomb_f_kub\(" "float fcomb_specular\(" "float fcomb_f_comb_fit\(" \
  "constant int FCOMB_MODEL_tmp \[\[function_constant\(0\)\]\];" "is_function_constant_defined\(FCOMB_MODEL_tmp\)"

check "spirv-cross --es --version 310" "$cross" "$tmp/s.spv" --es --version 310 --output "$tmp/s.es.comp"
check "ESSL has the models and the constant" contains "$tmp/s.es.comp" "${defs[@]}" "SPIRV_CROSS_CONSTANT_ID_0"
check "ESSL compiles" "$glslang" "$tmp/s.es.comp"

check "spirv-cross --msl (float16)" "$cross" "$tmp/h.spv" --msl --output "$tmp/h.metal"
check "MSL float16 is half" contains "$tmp/h.metal" "half fcomb_f_comb_f16\(" "half4 cubic;"
check "spirv-cross --hlsl 6.2 16-bit (float16)" "$cross" "$tmp/h.spv" --hlsl --shader-model 62 \
  --hlsl-enable-16bit-types --output "$tmp/h62.hlsl"
check "HLSL 6.2 float16 is half" contains "$tmp/h62.hlsl" "half fcomb_f_comb_f16\(" "half4 cubic;"
check "spirv-cross --hlsl 6.0 (float16)" "$cross" "$tmp/h.spv" --hlsl --shader-model 60 --output "$tmp/h60.hlsl"
check "HLSL 6.0 float16 is min16float" contains "$tmp/h60.hlsl" "min16float fcomb_f_comb_f16\("
check "HLSL 6.0 float16 compiles" "$glslang" -D -V -e main -S comp -o "$tmp/h60.spv" "$tmp/h60.hlsl"

finish "translate"
