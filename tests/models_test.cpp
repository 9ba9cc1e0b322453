#include <gtest/gtest.h>
#include "models/model.hpp"
TEST(Smoke, FcombAt80) { EXPECT_GT(fcomb::ModelInstance(fcomb::Model::f_comb, 80)(1.0), 0.99); }
