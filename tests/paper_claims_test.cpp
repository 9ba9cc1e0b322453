// The reproduced figures stay where we measured them (README, "Reproducing the paper"): a regression in a
// model, a source or a metric definition moves one of these and fails here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "analysis/error_metrics.hpp"
#include "analysis/paper_claims.hpp"
#include "analysis/sweep.hpp"

namespace fcomb {
namespace {

class PaperClaims : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::vector<double> ns;
    for (int n = 5; n <= 256; ++n) ns.push_back(n);
    claims_ = new std::vector<ClaimCheck>(check_paper_claims(sweep_models(ns)));
  }
  static void TearDownTestSuite() { delete claims_; }
  static const ClaimCheck& find(const std::string& figure, const std::string& claim_part) {
    for (const auto& c : *claims_) {
      if (c.figure == figure && c.claim.find(claim_part) != std::string::npos) return c;
    }
    throw std::runtime_error("no claim " + claim_part);
  }
  static std::vector<ClaimCheck>* claims_;
};
std::vector<ClaimCheck>* PaperClaims::claims_ = nullptr;

TEST_F(PaperClaims, Fig7MaxAbsoluteErrors) {
  EXPECT_NEAR(find("Fig. 7", "F_KUB").measured, 0.1056, 0.001);
  EXPECT_NEAR(find("Fig. 7", "F_KV").measured, 0.2792, 0.001);
  // F_COMB: 0.042 with exact coefficients; the paper's 0.06 is what its own power-of-two fits give.
  EXPECT_NEAR(find("Fig. 7", "F_COMB").measured, 0.0420, 0.001);
  EXPECT_NEAR(find("Fig. 7", "F_COMB").measured_fit, 0.0599, 0.001);
  EXPECT_FALSE(find("Fig. 7", "F_COMB").reproduced);
  EXPECT_TRUE(find("Fig. 7", "F_KUB").reproduced);
}

TEST_F(PaperClaims, Fig6EpicenterRelativeError) {
  EXPECT_NEAR(find("Fig. 6", "f_comb").measured, 0.0301, 0.0005);
  EXPECT_NEAR(find("Fig. 6", "f_kv").measured, 0.0301, 0.0005);
  EXPECT_NEAR(find("Fig. 6", "f_kub").measured, 0.0291, 0.0005);
}

TEST_F(PaperClaims, Fig5KvShare) {
  EXPECT_NEAR(find("Fig. 5", "(angle)").measured, 0.3941, 0.002);
  EXPECT_NEAR(find("Fig. 5", "(arc length)").measured, 0.4050, 0.002);
  // With the paper's own fits and simplified connect, the arc-length share is the paper's 40.2 %.
  EXPECT_NEAR(find("Fig. 5", "(arc length)").measured_fit, 0.4022, 0.001);
}

// The README's paper-claims table is generated (tools/readme_tables.py) from the committed
// report/data/analyze/analyze.json; a fresh computation must give that file's numbers, every column (exact, the
// printed closed forms, the power-of-two fits) and every verdict. Tolerance 1e-6 relative: the computation is
// deterministic double arithmetic, so only a change of libm or of the code moves it.
TEST_F(PaperClaims, TheCommittedAnalysisIsWhatAFreshRunGives) {
  std::ifstream in(FCOMB_REPORT_ANALYZE_JSON);
  ASSERT_TRUE(in) << FCOMB_REPORT_ANALYZE_JSON;
  const nlohmann::json committed = nlohmann::json::parse(in).at("paper_claims");
  ASSERT_EQ(committed.size(), claims_->size());
  for (std::size_t i = 0; i < claims_->size(); ++i) {
    const ClaimCheck& fresh = (*claims_)[i];
    const nlohmann::json& c = committed[i];
    ASSERT_EQ(c.at("figure").get<std::string>(), fresh.figure);
    ASSERT_EQ(c.at("claim").get<std::string>(), fresh.claim);
    EXPECT_EQ(c.at("reproduced").get<bool>(), fresh.reproduced) << fresh.claim;
    EXPECT_EQ(c.at("paper").get<double>(), fresh.paper) << fresh.claim;
    for (const auto& [key, value] : {std::pair{"measured_exact", fresh.measured},
                                     {"measured_paper_closed_form", fresh.measured_closed_form},
                                     {"measured_paper_fit", fresh.measured_fit}}) {
      if (c.at(key).is_null()) {
        EXPECT_TRUE(std::isnan(value)) << fresh.claim << " " << key << " " << value;
      } else {
        const double v = c.at(key).get<double>();
        EXPECT_NEAR(value, v, 1e-6 * std::abs(v)) << fresh.claim << " " << key;
      }
    }
  }
}

// The README's "Beyond the paper" sentence, computed fresh for every integer n in [1, 1000] (exact coefficients, the
// analysis' own error measure): Schlick's max error 0.203 and never below 0.15; the spherical Gaussian 0.058 at
// n = 5 and below F_COMB from n = 10 on (not below it at n = 9); F_COMB 0.0129 at n = 4 (its minimum over n >= 4)
// to 0.043, and 0.19 at n = 1.
TEST(BeyondThePaper, TheReadmeSentence) {
  auto max_abs = [](Model m, double n) { return measure_error(ModelInstance(m, n), epicenter_u(n)).max_abs; };
  double schlick_max = 0.0, schlick_min = 1.0, comb_min = 1.0, comb_max = 0.0, comb_argmin = 0.0;
  double sg_last_not_below = 0.0;
  for (int n = 1; n <= 1000; ++n) {
    const double schlick = max_abs(Model::schlick, n), sg = max_abs(Model::spherical_gaussian, n);
    const double comb = max_abs(Model::f_comb, n);
    schlick_max = std::max(schlick_max, schlick);
    if (n >= 5) schlick_min = std::min(schlick_min, schlick);
    if (n >= 4 && comb < comb_min) {
      comb_min = comb;
      comb_argmin = n;
    }
    if (n >= 4) comb_max = std::max(comb_max, comb);
    if (n >= 2 && !(sg < comb)) sg_last_not_below = n;
  }
  EXPECT_NEAR(schlick_max, 0.203, 0.0005);
  EXPECT_GT(schlick_min, 0.15);
  EXPECT_NEAR(max_abs(Model::spherical_gaussian, 5), 0.058, 0.0005);
  EXPECT_EQ(sg_last_not_below, 9.0);
  EXPECT_EQ(comb_argmin, 4.0);
  EXPECT_NEAR(comb_min, 0.0129, 0.00005);
  EXPECT_NEAR(comb_max, 0.043, 0.0005);
  EXPECT_NEAR(max_abs(Model::f_comb, 1), 0.19, 0.005);
}

}  // namespace
}  // namespace fcomb
