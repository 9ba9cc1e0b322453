// The GPU-vs-CPU conformance harness: dispatches every variant over a cos(gamma) x n grid on a Vulkan device,
// reads the results back and checks each against the double-precision reference of the same formula.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "conform/grid.hpp"
#include "conform/variants.hpp"
#include "fcomb/vk/device.hpp"

namespace fcomb::conform {

struct ConformOptions {
  std::size_t cosine_count = 4096;
  std::size_t shininess_count = 64;
  CoeffSource source = CoeffSource::exact;  // for the host-computed coefficients, where a model has the source
  std::vector<std::string> variants;        // names; empty: all (fp16 ones only if the device has shaderFloat16)
  std::size_t worst = 5;                    // offenders listed per variant
  // Fault injection, for proving the harness fails on a wrong shader (tests only):
  double perturb_b1 = 0.0;                 // relative change applied to every lobe's cubic b1 before upload
  std::optional<int> glsl_model_override;  // run this FCOMB_MODEL_* id but compare with the variant's reference
  std::vector<uint32_t> spirv_override;    // run this kernel instead of the embedded one
};

struct Offender {
  float x;  // the input: cosine (fp32) or t = 1 - c (fp16); BRDFs: N.H
  float n;
  double gpu;
  double expected;  // nearest acceptable reference value
  double tolerance;
  std::vector<float> tuple = {};  // BRDFs: the whole input (N.L, N.V, N.H, V.H)
};

struct BandError {
  std::string band;      // "[5, 32)" ...
  double max_abs = 0.0;  // vs exact c^n
  double max_rel_epicenter = 0.0;
  double rms = 0.0;  // over the grid's samples with u <= min(n, 10)
};

struct VariantResult {
  Variant variant;
  std::string source;      // coefficient source actually used
  std::size_t inputs = 0;  // inputs per lobe: the grid's (fp16: plus its hard t), plus the variant's own
  std::size_t checked = 0;
  std::size_t failures = 0;           // outside every acceptable value's tolerance
  std::size_t unwritten = 0;          // results still holding the sentinel
  std::size_t non_finite = 0;         // NaN or inf results
  std::size_t out_of_range = 0;       // results outside [0, 1]
  std::size_t skipped_n = 0;          // shininess values the source does not cover
  std::size_t either_side = 0;        // results with more than one acceptable value (threshold, denormal, boundary)
  std::size_t other_side = 0;         // of those, results only the other side's value explains (the GPU took it)
  double max_abs_vs_reference = 0.0;  // over inputs away from branch thresholds
  double max_rel_vs_reference = 0.0;  // the same, relative, where the reference is above 2^-100 (BRDFs' measure)
  double max_tolerance_ratio = 0.0;   // max |gpu - expected| / tolerance
  bool absolute_target_met = true;    // fp32 non-pow lobe models: max_abs_vs_reference <= 2e-6 (not the BRDFs)
  std::vector<Offender> worst;
  std::vector<BandError> bands;
  // A variant that checked nothing (every n skipped by its source) has not passed: it has shown nothing.
  bool passed() const {
    return checked > 0 && failures == 0 && unwritten == 0 && non_finite == 0 && out_of_range == 0 &&
           absolute_target_met;
  }
};

struct ConformReport {
  std::string device;
  std::string driver;
  std::size_t cosines = 0, shininess = 0;
  std::vector<VariantResult> results;
  std::vector<std::string> skipped_variants;  // with the reason
  bool inputs_intact = true;                  // input buffers read back unchanged after the dispatches
  bool passed() const;
};

// The fp32 absolute target for every model except exact pow (README, "Conformance").
inline constexpr double kAbsoluteTarget = 2e-6;

// Throws std::invalid_argument for unknown variant names or a bad grid size.
ConformReport run_conformance(const vk::Device& device, const ConformOptions& options);

}  // namespace fcomb::conform
