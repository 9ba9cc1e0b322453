// One material's GPU block as JSON, named as the shader reads it, for integrators who upload it themselves
// (`fcomb coeffs --json`, and the C++ API beside gpu::lobe_params).
#pragma once

#include <nlohmann/json.hpp>

#include "models/model.hpp"

namespace fcomb::gpu {

// {"struct": "FcombLobe", "layout": ..., "model_define": "FCOMB_MODEL_F_COMB", "model_id": 7,
//  "members": {"cubic": [4], "epicenter": [4], "shape": [4]}, "float32_bits": {same, as "0x3f800000" strings}}:
// the member names and order of `struct FcombLobe` in shaders/include/fcomb/lobe.glsl, and the float32 values
// lobe_params(m) uploads (each exactly representable, so a JSON reader rounding to float gets the same bits).
nlohmann::json lobe_block_json(const ModelInstance& m);

}  // namespace fcomb::gpu
