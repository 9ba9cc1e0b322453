// The reproduced figures stay where we measured them (README, "Reproducing the paper"): a regression in a
// model, a source or a metric definition moves one of these and fails here.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace fcomb
