#include <gtest/gtest.h>

#include <string>

#include "semcollapse/errors.hpp"
#include "semcollapse/params.hpp"

using namespace semcollapse;

TEST(Params, DefaultsAreThePapers) {
  const Params p;
  EXPECT_EQ(p.alpha, 2);
  EXPECT_EQ(p.beta, 1);
  EXPECT_EQ(p.gamma, 0.01);
  EXPECT_EQ(p.delta, 0.01);
  EXPECT_EQ(p.lambda1, 10);
  EXPECT_EQ(p.lambda2, 1);
  EXPECT_EQ(p.lambda3, 10);
  EXPECT_EQ(p.lambda4, 1);
  EXPECT_EQ(p.lambda5, 1e-5);
  EXPECT_EQ(p.lambda6, 1);
  EXPECT_EQ(p.lambda7, 0.01);
  EXPECT_EQ(p.svm_c, 1e5);
  EXPECT_EQ(p.min_occupancy, 0.1);
}

TEST(Params, WithoutPointCloudPresetMatchesTable1) {
  const Params p = preset("without_point_cloud");
  EXPECT_FALSE(p.use_point_cloud);
  EXPECT_EQ(p.lambda6, 0);
  EXPECT_EQ(p.lambda7, 0);
  EXPECT_EQ(p.alpha, 0);
  EXPECT_EQ(p.beta, 0);
  EXPECT_EQ(p.gamma, 0);
  EXPECT_EQ(p.delta, 1);
}

TEST(Params, EveryPresetNameResolves) {
  int count = 0;
  for (const char* const* name = preset_names(); *name; ++name, ++count) EXPECT_NO_THROW(preset(*name));
  EXPECT_EQ(count, 8);
  EXPECT_THROW(preset("nonsense"), InputError);
}

TEST(Params, UrbanPresetDividesTheSemanticWeightsAndTestsShortfallsAgainstChance) {
  const Params paper, urban = preset("urban");
  EXPECT_DOUBLE_EQ(urban.beta, paper.beta / 1000);
  EXPECT_DOUBLE_EQ(urban.gamma, paper.gamma / 1000);
  EXPECT_EQ(urban.alpha, paper.alpha);
  EXPECT_EQ(urban.delta, paper.delta);
  EXPECT_EQ(urban.lambda6, paper.lambda6);
  EXPECT_EQ(urban.label_support, paper.label_support);
  EXPECT_EQ(urban.occupancy, Occupancy::Poisson);
}

TEST(Params, ValidationNamesTheBadValue) {
  Params p;
  p.target_edges = 100;
  EXPECT_NO_THROW(p.validate());
  p.point_fraction = 0;
  try {
    p.validate();
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("point_fraction"), std::string::npos);
  }
  Params none;  // no stopping criterion at all
  EXPECT_THROW(none.validate(), InputError);
}
