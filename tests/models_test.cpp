// Every model: range [0, 1] everywhere, defined outputs on hard inputs, domain errors, catalogue names.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "models/domain.hpp"
#include "models/model.hpp"

namespace fcomb {
namespace {

std::vector<ModelInstance> every_instance(double n) {
  std::vector<ModelInstance> out;
  for (Model m : kAllModels) {
    for (auto s : {CoeffSource::exact, CoeffSource::paper_closed_form, CoeffSource::paper_fit}) {
      if (!supports_source(m, s)) continue;
      const bool paper_range = s == CoeffSource::paper_fit || (m == Model::f_comb && s != CoeffSource::exact);
      if (paper_range && (n < 5 || n > 256)) continue;
      out.emplace_back(m, n, s);
    }
  }
  return out;
}

TEST(Models, EveryOutputIsInUnitRangeOnTheWholeDomain) {
  std::vector<double> ns{1.0, 1.5, 2.0, 3.0, 3.7, 4.0, 5.0, 31.999, 32.0, 99.999, 100.0, 256.0, 257.0, 1000.0, 10000.0};
  for (double n = 1.0; n <= 10000.0; n *= 1.15) ns.push_back(n);
  for (double n : ns) {
    for (const auto& m : every_instance(n)) {
      for (int i = 0; i <= 20000; ++i) {
        // Half the points uniform in c, half crowded into the lobe.
        const double c = i <= 10000 ? i / 10000.0 : 1.0 - std::min(1.0, 30.0 / n) * (i - 10000) / 10000.0;
        const double f = m(c);
        ASSERT_TRUE(f >= 0.0 && f <= 1.0)
            << to_string(m.model()) << " " << to_string(m.source()) << " n=" << n << " c=" << c << " f=" << f;
      }
    }
  }
}

TEST(Models, HardInputsHaveDefinedOutputs) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  for (double n : {1.0, 5.0, 80.0, 10000.0}) {
    for (const auto& m : every_instance(n)) {
      for (double c : {-1.0, -0.0, 0.0, -inf, nan}) {
        EXPECT_EQ(m(c), 0.0) << to_string(m.model()) << " n=" << n << " c=" << c;
      }
      // c > 0 but denormal: the polynomials and Schlick are ~c there, the spherical Gaussian is exp(-n) (its
      // raw value at grazing; it is forced to 0 only at c <= 0).
      const double tiny = std::numeric_limits<double>::denorm_min();
      const double bound = m.model() == Model::spherical_gaussian ? std::exp(-n) : 1e-300;
      EXPECT_LE(m(tiny), bound) << to_string(m.model()) << " n=" << n;
      // Unnormalised vectors: c slightly above 1 is clamped to 1.
      for (double c : {std::nextafter(1.0, 2.0), 1.001, inf}) {
        EXPECT_EQ(m(c), m(1.0)) << to_string(m.model()) << " n=" << n << " c=" << c;
      }
    }
  }
}

TEST(Models, PeakValues) {
  for (double n : {1.0, 80.0, 10000.0}) {
    for (Model m : {Model::blinn_phong, Model::phong, Model::schlick, Model::spherical_gaussian, Model::f_kv,
                    Model::f_kub, Model::f_comb}) {
      EXPECT_NEAR(ModelInstance(m, n)(1.0), 1.0, 1e-12) << to_string(m) << " n=" << n;
    }
  }
  // F_KUB2 is not pinned at c = 1 (paper sec. 3): ~0.84 for large n, which is why F_COMB uses F_KV there.
  EXPECT_NEAR(ModelInstance(Model::f_kub2, 80.0)(1.0), 0.8467, 1e-4);
}

TEST(Models, InvalidShininessIsADomainError) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  for (Model m : kAllModels) {
    for (double n : {0.0, -1.0, 0.999, 10000.001, nan, inf, -inf}) {
      EXPECT_THROW(ModelInstance(m, n), DomainError) << to_string(m) << " n=" << n;
    }
  }
  for (double n : {4.999, 256.001, 1000.0}) {
    EXPECT_THROW(ModelInstance(Model::f_kub2, n, CoeffSource::paper_fit), DomainError) << n;
    EXPECT_THROW(ModelInstance(Model::f_comb, n, CoeffSource::paper_fit), DomainError) << n;
    EXPECT_THROW(ModelInstance(Model::f_comb, n, CoeffSource::paper_closed_form), DomainError) << n;
  }
  EXPECT_THROW(ModelInstance(Model::f_kub, 80.0, CoeffSource::paper_fit), DomainError);
  EXPECT_THROW(ModelInstance(Model::schlick, 80.0, CoeffSource::paper_fit), DomainError);
  EXPECT_NO_THROW(ModelInstance(Model::f_comb, 1.0));
  EXPECT_NO_THROW(ModelInstance(Model::f_comb, 10000.0));
}

TEST(Models, NamesRoundTrip) {
  for (Model m : kAllModels) EXPECT_EQ(parse_model(to_string(m)), m);
  EXPECT_FALSE(parse_model("F_COMB").has_value());
  for (auto s : {CoeffSource::exact, CoeffSource::paper_closed_form, CoeffSource::paper_fit}) {
    EXPECT_EQ(parse_coeff_source(to_string(s)), s);
  }
}

TEST(Models, ClosedFormsMatchTheirDefinitions) {
  // Spot values against the paper's formulas written out plainly.
  const double n = 80.0, c = 0.99;
  EXPECT_NEAR(ModelInstance(Model::schlick, n)(c), c / (n - n * c + c), 1e-14);
  EXPECT_NEAR(ModelInstance(Model::f_kv, n)(c), 0.786 * n * c * c + (1 - 0.786 * n) * c, 1e-14);
  EXPECT_NEAR(ModelInstance(Model::spherical_gaussian, n)(c), std::exp(n * (c - 1)), 1e-15);
  EXPECT_NEAR(ModelInstance(Model::blinn_phong, n)(c), std::pow(c, n), 1e-15);
  EXPECT_EQ(ModelInstance(Model::f_kv, n)(0.9), 0.0);  // clipped: 0.9 < 1 - 1/(0.786 n)
}

}  // namespace
}  // namespace fcomb
