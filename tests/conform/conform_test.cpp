// The conformance harness on lavapipe with validation on: it passes the real kernels and fails wrong ones.
#include <gtest/gtest.h>

#include "lavapipe_fixture.hpp"

#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "conform/harness.hpp"
#include "conform/tolerance.hpp"
#include "fcomb/vk/device.hpp"
#include "fcomb/vk/instance.hpp"
#include "fcomb/vk/physical_device.hpp"
#include "fcomb/vk/shader.hpp"
#include "gpu/lobe_params.hpp"

namespace fcomb::conform {
namespace {

class Conform : public test::LavapipeTest {
 protected:
  static ConformOptions small(std::vector<std::string> variants) {
    ConformOptions o;
    o.cosine_count = 1024;
    o.shininess_count = 24;
    o.variants = std::move(variants);
    return o;
  }
  static std::vector<uint32_t> kernel(const char* name) {
    return vk::load_spirv(std::filesystem::path(FCOMB_CONFORM_TEST_SPIRV_DIR) / name);
  }
};

// The full default grid, every variant: what `fcomb conform` runs.
TEST_F(Conform, EveryVariantPassesOnTheDefaultGrid) {
  const ConformReport r = run_conformance(*device_, ConformOptions{});
  ASSERT_EQ(r.results.size(),
            21u);  // 10 models + 2 in-shader (fits, minimax per pixel) + 2 f_pieces + 2 BRDFs + 5 fp16
  for (const auto& v : r.results) {
    EXPECT_TRUE(v.passed()) << v.variant.name << ": " << v.failures << " failures, ratio " << v.max_tolerance_ratio;
    EXPECT_EQ(v.checked, v.inputs * r.shininess) << v.variant.name;
    // The grid's inputs, plus float16's three hard t, plus F_PIECES' 5 per piece boundary per lobe.
    const std::size_t own = v.variant.precision == Precision::fp16 ? 3
                            : v.variant.block == Block::pieces     ? 5 * r.shininess
                                                                   : 0;
    if (v.variant.block == Block::brdf) {
      EXPECT_EQ(v.inputs, brdf_tuples().size() / 4) << v.variant.name;  // the tuples alone, not the cosine grid
    } else if (v.variant.block == Block::pieces) {
      EXPECT_GT(v.inputs, r.cosines + own) << v.variant.name;  // at least one boundary (the tail) per lobe, most 2-5
    } else {
      EXPECT_EQ(v.inputs, r.cosines + own) << v.variant.name;
    }
    EXPECT_EQ(v.unwritten, 0u);
    EXPECT_EQ(v.non_finite, 0u);
  }
  EXPECT_TRUE(r.inputs_intact);
  EXPECT_TRUE(r.passed());
}

// The stability target: every float32 model but pow within 2e-6 of the double evaluation of the same formula.
TEST_F(Conform, Float32ModelsMeetTheAbsoluteTarget) {
  const ConformReport r = run_conformance(*device_, ConformOptions{});
  for (const auto& v : r.results) {
    if (v.variant.precision != Precision::fp32 || v.variant.block == Block::brdf ||
        v.variant.reference == Model::blinn_phong || v.variant.reference == Model::phong) {
      continue;
    }
    EXPECT_LE(v.max_abs_vs_reference, kAbsoluteTarget) << v.variant.name;
  }
}

TEST_F(Conform, PaperSourcesPassToo) {
  for (auto s : {CoeffSource::paper_closed_form, CoeffSource::paper_fit}) {
    // Only the models that have the source: F_KUB has no paper fit, and falling back to exact would test nothing.
    std::vector<std::string> names;
    for (Model m : {Model::f_kub, Model::f_kub2, Model::f_comb}) {
      if (supports_source(m, s)) names.emplace_back(to_string(m));
    }
    ConformOptions o = small(names);
    o.source = s;
    const ConformReport r = run_conformance(*device_, o);
    EXPECT_TRUE(r.passed()) << to_string(s);
    ASSERT_EQ(r.results.size(), names.size());
    for (const auto& v : r.results) {
      EXPECT_EQ(v.source, to_string(s)) << v.variant.name << " ran on another source";
      EXPECT_GT(v.checked, 0u) << v.variant.name;
    }
  }
}

TEST(ConformVerdict, AVariantThatCheckedNothingHasNotPassed) {
  VariantResult r;
  r.skipped_n = 75;  // every n outside the source's range: no result was compared with anything
  EXPECT_FALSE(r.passed());
  r.checked = 1;
  EXPECT_TRUE(r.passed());
}

TEST_F(Conform, FailsOnACoefficientPerturbedBy1e4) {
  ConformOptions o = small({"f_kub", "f_kub2", "f_comb"});
  o.perturb_b1 = 1e-4;
  const ConformReport r = run_conformance(*device_, o);
  EXPECT_FALSE(r.passed());
  for (const auto& v : r.results) EXPECT_GT(v.failures, 0u) << v.variant.name;
}

TEST_F(Conform, FailsOnASwappedModel) {
  ConformOptions o = small({"f_comb"});
  o.glsl_model_override = gpu::glsl_model_id(Model::f_kub);
  const ConformReport r = run_conformance(*device_, o);
  EXPECT_FALSE(r.passed());
  EXPECT_GT(r.results.at(0).failures, 1000u);
}

TEST_F(Conform, FailsOnAMissingCosineClamp) {
  ConformOptions o = small({"f_comb"});
  o.spirv_override = kernel("broken_no_cosine_clamp.comp.spv");
  const ConformReport r = run_conformance(*device_, o);
  EXPECT_FALSE(r.passed());
  EXPECT_GT(r.results.at(0).failures, 0u);
  EXPECT_GT(r.results.at(0).out_of_range, 0u);
  ASSERT_FALSE(r.results.at(0).worst.empty());
}

// The shader of the two-cubic block over the c q(u) block: what an engine that updated fcomb's host code but not
// its GLSL would run. Wrong on most of the lobe, so most results fail.
TEST_F(Conform, FailsOnTheTwoCubicSelectOverTheQuotientBlock) {
  ConformOptions o = small({"f_comb"});
  o.spirv_override = kernel("broken_f_comb_two_cubic.comp.spv");
  const ConformReport r = run_conformance(*device_, o);
  EXPECT_FALSE(r.passed());
  EXPECT_GT(r.results.at(0).failures, r.results.at(0).checked / 4);
}

// The fast pow passes with its derived tolerance, and two plausible wrong kernels fail: the mantissa split at 1
// (the log2 cubic used outside its fit) and exp2 without its floor at -127 (exponents shifted out of range).
TEST_F(Conform, FastPowPassesAndWrongKernelsFail) {
  ConformOptions o = small({"fast_pow"});
  const ConformReport good = run_conformance(*device_, o);
  ASSERT_EQ(good.results.size(), 1u);
  EXPECT_TRUE(good.passed()) << good.results[0].failures << " failures, ratio " << good.results[0].max_tolerance_ratio;
  for (const char* spv : {"broken_fast_pow_split_at_one.comp.spv", "broken_fast_pow_no_exp2_floor.comp.spv"}) {
    o.spirv_override = kernel(spv);
    const ConformReport r = run_conformance(*device_, o);
    EXPECT_FALSE(r.passed()) << spv;
    EXPECT_GT(r.results.at(0).failures, 0u) << spv;
  }
}

TEST_F(Conform, FailsOnAMissingResultClamp) {
  ConformOptions o = small({"f_kub2"});
  o.spirv_override = kernel("broken_no_result_clamp.comp.spv");
  const ConformReport r = run_conformance(*device_, o);
  EXPECT_FALSE(r.passed());
  EXPECT_GT(r.results.at(0).out_of_range, 0u);
}

// The per-pixel minimax F_COMB (block computed in the shader from n) passes with its derived tolerances, and two
// plausible wrong kernels fail: one segment for every n, and a linear instead of quadratic fit in 1/n.
TEST_F(Conform, MinimaxPerPixelPassesAndWrongKernelsFail) {
  ConformOptions o = small({"f_comb_minimax_pp"});
  const ConformReport good = run_conformance(*device_, o);
  ASSERT_EQ(good.results.size(), 1u);
  EXPECT_TRUE(good.passed()) << good.results[0].failures << " failures, ratio " << good.results[0].max_tolerance_ratio;
  EXPECT_LE(good.results[0].max_abs_vs_reference, kAbsoluteTarget);
  for (const char* broken : {"broken_minimax_pp_one_segment.comp.spv", "broken_minimax_pp_no_x2_term.comp.spv"}) {
    o.spirv_override = kernel(broken);
    const ConformReport r = run_conformance(*device_, o);
    EXPECT_FALSE(r.passed()) << broken;
    EXPECT_GT(r.results.at(0).failures, 0u) << broken;
  }
}

TEST_F(Conform, FailsWhenResultsAreNotWritten) {
  ConformOptions o = small({"f_comb"});
  o.spirv_override = kernel("broken_skips_writes.comp.spv");
  const ConformReport r = run_conformance(*device_, o);
  EXPECT_FALSE(r.passed());
  EXPECT_GT(r.results.at(0).unwritten, 0u);
  EXPECT_EQ(r.results.at(0).failures, 0u);  // what was written is right: only the sentinel catches it
}

// F_PIECES runs on the same harness with its own block and kernel; wrong kernels and a perturbed block fail.
TEST_F(Conform, PiecesPassAndReadTheirOwnBlock) {
  const ConformReport r = run_conformance(*device_, small({"f_pieces", "f_pieces_indexed"}));
  ASSERT_EQ(r.results.size(), 2u);
  EXPECT_TRUE(r.passed());
  for (const VariantResult& v : r.results) {
    EXPECT_TRUE(v.passed()) << v.variant.name << ": " << v.failures << " failures, ratio " << v.max_tolerance_ratio;
    EXPECT_EQ(v.skipped_n, 0u);
    EXPECT_EQ(v.checked, v.inputs * r.shininess);
    EXPECT_GT(v.inputs, r.cosines);  // the boundary inputs
    // The either-piece rule is exercised: some boundary inputs have two acceptable values.
    EXPECT_GT(v.either_side, 0u) << v.variant.name;
    EXPECT_LE(v.max_abs_vs_reference, kAbsoluteTarget);
    // It approximates c^n within the fit's target (1e-3) in every band.
    ASSERT_FALSE(v.bands.empty());
    for (const auto& b : v.bands) EXPECT_LE(b.max_abs, 1.0e-3 + 1e-5) << v.variant.name << " " << b.band;
  }
}

// The README publishes how many results each broken kernel fails on the tests' small grid (lavapipe): each count
// is held here within 10 %, so a harness that grew blind to part of a fault (or the README) cannot go unnoticed.
void expect_published_count(std::size_t measured, double published, const std::string& what) {
  EXPECT_NEAR(static_cast<double>(measured), published, 0.1 * published)
      << what << " (README says " << published << ")";
}

TEST_F(Conform, PiecesFailOnAnOffByOneIndex) {
  ConformOptions o = small({"f_pieces"});
  o.spirv_override = kernel("broken_pieces_off_by_one.comp.spv");
  const ConformReport r = run_conformance(*device_, o);
  RecordProperty("harness_failures", static_cast<int>(r.results.at(0).failures));
  RecordProperty("harness_out_of_range", static_cast<int>(r.results.at(0).out_of_range));
  RecordProperty("harness_max_tolerance_ratio", fmt::format("{:.3g}", r.results.at(0).max_tolerance_ratio));
  EXPECT_FALSE(r.passed());
  EXPECT_GT(r.results.at(0).failures, 1000u);
  expect_published_count(r.results.at(0).failures, 30701, "off-by-one piece index failures");
}

TEST_F(Conform, PiecesFailOnAMissingResultClamp) {
  ConformOptions o = small({"f_pieces"});
  o.spirv_override = kernel("broken_pieces_no_result_clamp.comp.spv");
  const ConformReport r = run_conformance(*device_, o);
  RecordProperty("harness_failures", static_cast<int>(r.results.at(0).failures));
  RecordProperty("harness_out_of_range", static_cast<int>(r.results.at(0).out_of_range));
  RecordProperty("harness_max_tolerance_ratio", fmt::format("{:.3g}", r.results.at(0).max_tolerance_ratio));
  EXPECT_FALSE(r.passed());
  EXPECT_GT(r.results.at(0).out_of_range, 0u);
  expect_published_count(r.results.at(0).out_of_range, 280, "results above 1 without the clamp");
}

TEST_F(Conform, PiecesFailOnACoefficientPerturbedBy1e4) {
  ConformOptions o = small({"f_pieces"});
  o.perturb_b1 = 1e-4;
  const ConformReport r = run_conformance(*device_, o);
  RecordProperty("harness_failures", static_cast<int>(r.results.at(0).failures));
  RecordProperty("harness_out_of_range", static_cast<int>(r.results.at(0).out_of_range));
  RecordProperty("harness_max_tolerance_ratio", fmt::format("{:.3g}", r.results.at(0).max_tolerance_ratio));
  EXPECT_FALSE(r.passed());
  EXPECT_GT(r.results.at(0).failures, 0u);
  expect_published_count(r.results.at(0).failures, 27931, "perturbed t^1 coefficient failures");
}

// The physically based BRDFs: their own kernel and cosine 4-tuples on the same harness. The real kernels pass with
// a tolerance that is tight enough to matter (max error / tolerance not absurdly small), and zero validation
// messages (the fixture's TearDown); wrong kernels fail.
TEST_F(Conform, BrdfsPassWithADerivedTolerance) {
  ConformOptions o;  // the default grid
  o.variants = {"cook_torrance", "low_abc"};
  const ConformReport r = run_conformance(*device_, o);
  ASSERT_EQ(r.results.size(), 2u);
  EXPECT_TRUE(r.passed());
  EXPECT_TRUE(r.inputs_intact);
  for (const VariantResult& v : r.results) {
    EXPECT_TRUE(v.passed()) << v.variant.name << ": " << v.failures << " failures, ratio " << v.max_tolerance_ratio;
    EXPECT_EQ(v.skipped_n, 0u);
    EXPECT_EQ(v.checked, v.inputs * r.shininess);
    EXPECT_EQ(v.unwritten, 0u);
    EXPECT_EQ(v.non_finite, 0u);
    EXPECT_EQ(v.out_of_range, 0u);
    EXPECT_TRUE(v.bands.empty());                              // no error vs c^n
    EXPECT_GT(v.max_tolerance_ratio, 1e-3) << v.variant.name;  // else the bound is too loose to catch anything
    EXPECT_LT(v.max_tolerance_ratio, 1.0) << v.variant.name;
    RecordProperty(v.variant.name + "_max_tolerance_ratio", fmt::format("{:.3g}", v.max_tolerance_ratio));
    RecordProperty(v.variant.name + "_max_rel", fmt::format("{:.3g}", v.max_rel_vs_reference));
  }
}

TEST_F(Conform, BrdfsFailOnFresnelExponent4) {
  ConformOptions o = small({"cook_torrance", "low_abc"});
  o.spirv_override = kernel("broken_brdf_fresnel4.comp.spv");
  const ConformReport r = run_conformance(*device_, o);
  EXPECT_FALSE(r.passed());
  for (const VariantResult& v : r.results) {
    RecordProperty(v.variant.name + "_failures", static_cast<int>(v.failures));
    EXPECT_GT(v.failures, 1000u) << v.variant.name;
    expect_published_count(v.failures, v.variant.name == "cook_torrance" ? 44317 : 46378,
                           v.variant.name + " Fresnel exponent 4 failures");
  }
}

TEST_F(Conform, BrdfFailsWithoutTheNdotLCut) {
  ConformOptions o = small({"cook_torrance"});
  o.spirv_override = kernel("broken_brdf_no_nl_cut.comp.spv");
  const ConformReport r = run_conformance(*device_, o);
  RecordProperty("harness_failures", static_cast<int>(r.results.at(0).failures));
  EXPECT_FALSE(r.passed());
  EXPECT_GT(r.results.at(0).failures, 0u);
  ASSERT_FALSE(r.results.at(0).worst.empty());
  EXPECT_LE(r.results.at(0).worst[0].tuple.at(0), 0.0f);  // the offenders are the unlit tuples
  EXPECT_EQ(r.results.at(0).worst[0].expected, 0.0);
  expect_published_count(r.results.at(0).failures, 8552, "no N.L cut failures");
}

TEST_F(Conform, BrdfFailsWithoutTheCos4Term) {
  ConformOptions o = small({"cook_torrance"});
  o.spirv_override = kernel("broken_brdf_no_cos4.comp.spv");
  const ConformReport r = run_conformance(*device_, o);
  RecordProperty("harness_failures", static_cast<int>(r.results.at(0).failures));
  EXPECT_FALSE(r.passed());
  EXPECT_GT(r.results.at(0).failures, 1000u);
  expect_published_count(r.results.at(0).failures, 34370, "D without cos^4 failures");
}

TEST_F(Conform, BrdfsFailOnAPerturbedParameter) {
  ConformOptions o = small({"cook_torrance", "low_abc"});
  o.perturb_b1 = 1e-4;  // Cook-Torrance F0, Low ABC B, in the uploaded block only
  const ConformReport r = run_conformance(*device_, o);
  EXPECT_FALSE(r.passed());
  for (const VariantResult& v : r.results) EXPECT_GT(v.failures, 0u) << v.variant.name;
}

TEST_F(Conform, UnknownVariantIsRejected) {
  EXPECT_THROW(run_conformance(*device_, small({"f_cube"})), std::invalid_argument);
}

// Tolerances are derived, not tuned: spot values of the derivation.
TEST(Tolerance, DerivedBoundsHaveTheDocumentedSize) {
  const Variant comb = *find_variant("f_comb", true);
  const ModelInstance m(Model::f_comb, 80.0);
  const auto e = expected_values(comb, m, 0.99f);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_GT(e[0].tolerance, 1e-7);
  EXPECT_LT(e[0].tolerance, 2e-6);
  // pow at n = 2048, c^n ~ 0.5: the spec bound is ~7e-4 relative (shared/notes/vulkan-lavapipe.md, sec. 1).
  const Variant bp = *find_variant("blinn_phong", true);
  const ModelInstance p(Model::blinn_phong, 2048.0);
  const float c = static_cast<float>(std::pow(0.5, 1.0 / 2048.0));
  const auto ep = expected_values(bp, p, c);
  EXPECT_NEAR(ep[0].tolerance / ep[0].value, 7.1e-4, 0.7e-4);
}

TEST(Tolerance, ThresholdsAcceptEitherSide) {
  const Variant comb = *find_variant("f_comb", true);
  // n = 1: u = 1 - c, so the float nearest the junction is within its rounding slack (at large n the float
  // grid of c is coarser than the slack and never lands there).
  const ModelInstance m(Model::f_comb, 1.0);
  const float c = static_cast<float>(1.0 - m.comb()->u_connect);
  EXPECT_EQ(expected_values(comb, m, c).size(), 2u);
  EXPECT_EQ(expected_values(comb, m, 0.99f).size(), 1u);
}

TEST(Tolerance, PieceBoundariesAcceptEitherPiece) {
  // Small n: the float grid of c near the first boundary (s = 1) is finer than its rounding slack, so the nearest
  // float lands within it (at large n it is coarser and never does).
  CubicPieces p;
  for (double n : {2.0, 3.0, 5.0, 8.0}) {
    p = fit_cubic_pieces(n, kPiecesConformTarget);
    if (p.k >= 2) break;
  }
  ASSERT_GE(p.k, 2);
  const double h = p.u_tail / p.k;
  const auto e = expected_pieces_values(p, static_cast<float>(1.0 - h / p.n));
  ASSERT_EQ(e.size(), 2u);
  EXPECT_LE(std::abs(e[0].value - e[1].value), 2.0 * p.max_error);  // at most the jump between the two pieces
  EXPECT_GT(e[0].tolerance, 0.0);
  EXPECT_LT(e[0].tolerance, 2e-6);
  EXPECT_EQ(expected_pieces_values(p, static_cast<float>(1.0 - 0.5 * h / p.n)).size(), 1u);
}

}  // namespace
}  // namespace fcomb::conform
