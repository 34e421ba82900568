#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "libsvm_reference.hpp"
#include "planes/svm.hpp"

using namespace semcollapse;

namespace {

struct Labeled {
  std::vector<Vec3> points;
  std::vector<char> positive;
};

const Vec3 kTrueNormal = Vec3(1, 2, -0.5).normalized();
constexpr double kTrueOffset = 0.2;

/// Points in the unit cube, positive above the true plane; none within `gap` of it;
/// a share `flip` of the labels flipped.
Labeled sample(int count, double gap, double flip, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(-1, 1), coin(0, 1);
  Labeled set;
  while (static_cast<int>(set.points.size()) < count) {
    const Vec3 p(unit(random), unit(random), unit(random));
    const double d = kTrueNormal.dot(p) - kTrueOffset;
    if (std::abs(d) < gap) continue;
    set.points.push_back(p);
    set.positive.push_back((d > 0) != (coin(random) < flip));
  }
  return set;
}

double angle_degrees(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180 / M_PI;
}

Labeled transformed(Labeled set, double scale, const Vec3& shift) {
  for (Vec3& p : set.points) p = scale * p + shift;
  return set;
}

}  // namespace

TEST(Svm, SeparableSetGivesTheTruePlaneAndNoError) {
  const Labeled set = sample(200, 0.05, 0, 1);
  const PlaneFit fit = fit_separating_plane(set.points, set.positive, 1e5);
  ASSERT_TRUE(fit.valid);
  EXPECT_EQ(fit.error_fraction, 0);
  EXPECT_LT(angle_degrees(fit.plane.normal, kTrueNormal), 3);
  EXPECT_NEAR(fit.plane.normal.norm(), 1, 1e-12);
  EXPECT_NEAR(fit.plane.offset, kTrueOffset, 0.03);
  for (std::size_t i = 0; i < set.points.size(); ++i)
    EXPECT_EQ(fit.plane.signed_distance(set.points[i]) > 0, set.positive[i] != 0);
}

TEST(Svm, NoisyLabelsGiveTheirShareOfErrorAndAClosePlane) {
  const Labeled set = sample(300, 0, 0.05, 2);
  const PlaneFit fit = fit_separating_plane(set.points, set.positive, 1e5);
  ASSERT_TRUE(fit.valid);
  EXPECT_GT(fit.error_fraction, 0.02);
  EXPECT_LT(fit.error_fraction, 0.09);
  EXPECT_LT(angle_degrees(fit.plane.normal, kTrueNormal), 6);
}

TEST(Svm, LargeSetIsThinnedAndStillFitsAllPoints) {
  const Labeled set = sample(3000, 0, 0.05, 3);
  const PlaneFit fit = fit_separating_plane(set.points, set.positive, 1e5);
  ASSERT_TRUE(fit.valid);
  EXPECT_LT(fit.error_fraction, 0.09);
  EXPECT_LT(angle_degrees(fit.plane.normal, kTrueNormal), 6);
}

TEST(Svm, PlaneDoesNotDependOnOffsetOrUnit) {
  // Same plane up to the solver's tolerance (eps 1e-3): rounding at the offset
  // perturbs the centred coordinates by 1e-9 of the cloud, which may change libsvm's path.
  const Labeled set = sample(200, 0, 0.05, 4);
  const PlaneFit fit = fit_separating_plane(set.points, set.positive, 1e5);
  const Vec3 shift(650000, 6.9e6, 120);
  for (const double scale : {1.0, 1e-3}) {
    const Labeled moved = transformed(set, scale, shift);
    const PlaneFit moved_fit = fit_separating_plane(moved.points, moved.positive, 1e5);
    ASSERT_TRUE(moved_fit.valid);
    EXPECT_LT(angle_degrees(moved_fit.plane.normal, fit.plane.normal), 0.05) << scale;
    EXPECT_NEAR((moved_fit.plane.offset - moved_fit.plane.normal.dot(shift)) / scale, fit.plane.offset, 1e-3)
        << scale;
    EXPECT_NEAR(moved_fit.error_fraction, fit.error_fraction, 0.011) << scale;
  }
}

TEST(Svm, OneSidedSetIsInvalid) {
  const Labeled set = sample(20, 0, 0, 5);
  EXPECT_FALSE(fit_separating_plane(set.points, std::vector<char>(20, 1), 1e5).valid);
  EXPECT_FALSE(fit_separating_plane(set.points, std::vector<char>(20, 0), 1e5).valid);
  EXPECT_FALSE(fit_separating_plane({Vec3(1, 1, 1), Vec3(1, 1, 1)}, {1, 0}, 1e5).valid);
  EXPECT_THROW(fit_separating_plane(set.points, {1, 0}, 1e5), std::invalid_argument);
}

TEST(Svm, ConcurrentFitsMatchSerialOnes) {
  std::vector<Labeled> sets;
  for (unsigned seed = 0; seed < 16; ++seed) sets.push_back(sample(100, 0, 0.05, 10 + seed));
  std::vector<PlaneFit> serial, parallel(sets.size());
  for (const Labeled& set : sets) serial.push_back(fit_separating_plane(set.points, set.positive, 1e5));
#pragma omp parallel for
  for (int i = 0; i < static_cast<int>(sets.size()); ++i)
    parallel[i] = fit_separating_plane(sets[i].points, sets[i].positive, 1e5);
  for (std::size_t i = 0; i < sets.size(); ++i) {
    EXPECT_EQ(parallel[i].plane.normal, serial[i].plane.normal);
    EXPECT_EQ(parallel[i].plane.offset, serial[i].plane.offset);
  }
}

TEST(PlaneFitCache, GivesBackTheFitOfTheSameSetInTheSameOrderOnly) {
  PlaneFitCache cache;
  PlaneFit fit;
  fit.valid = true;
  fit.plane = {Vec3::UnitX(), 0.25};
  fit.error_fraction = 0.125;
  const PlaneFitCache::Key key = {7 << 1 | 1, 3 << 1, 12 << 1 | 1};
  PlaneFit found;
  EXPECT_FALSE(cache.find(key, found));
  cache.insert(key, fit);
  ASSERT_TRUE(cache.find(key, found));
  EXPECT_TRUE(found.valid);
  EXPECT_EQ(found.plane.normal, fit.plane.normal);
  EXPECT_EQ(found.plane.offset, fit.plane.offset);
  EXPECT_EQ(found.error_fraction, fit.error_fraction);
  EXPECT_FALSE(cache.find({3 << 1, 7 << 1 | 1, 12 << 1 | 1}, found));  // another order: another solver path
  EXPECT_FALSE(cache.find({7 << 1, 3 << 1, 12 << 1 | 1}, found));      // a point on the other side
  EXPECT_FALSE(cache.find({7 << 1 | 1, 3 << 1}, found));               // a point fewer
}

namespace {

/// Training sets of the shapes the label planes meet, in a unit frame: separable or not,
/// a few points or a few hundred, repeated points, all points in one plane.
std::vector<Labeled> solver_problems() {
  std::vector<Labeled> problems;
  std::mt19937 random(42);
  std::uniform_int_distribution<int> size(2, 120);
  for (unsigned k = 0; k < 400; ++k) {
    const int count = k % 40 == 0 ? 300 : size(random);
    const double gap = k % 3 == 0 ? 0.1 : 0;
    const double flip = k % 4 == 0 ? 0 : 0.02 * (k % 5);
    Labeled set = sample(count, gap, flip, 1000 + k);
    if (k % 7 == 0)
      for (Vec3& p : set.points) p.z() = 0;  // a flat star: one feature carries nothing
    if (k % 11 == 0 && set.points.size() > 4) {  // the same point on both sides
      set.points[1] = set.points[0];
      set.positive[1] = !set.positive[0];
    }
    if (std::count(set.positive.begin(), set.positive.end(), 1) % static_cast<long>(set.points.size()) == 0)
      set.positive[0] = !set.positive[0];  // both sides present
    problems.push_back(set);
  }
  return problems;
}

}  // namespace

TEST(LinearSvc, GivesLibsvmsPlanesBitForBit) {
  // C = 0.5 holds many multipliers at the bound, C = 100 is the label planes' cap.
  const std::vector<Labeled> problems = solver_problems();
  for (std::size_t k = 0; k < problems.size(); ++k)
    for (const double c : {0.5, 100.0}) {
      const Labeled& set = problems[k];
      const UnitPlane reference = libsvm_linear_svc(set.points, set.positive, c, 1e-3);
      const UnitPlane plane = solve_linear_svc(set.points, set.positive, c, 1e-3);
      ASSERT_GT(reference.w.norm(), 0) << k;
      // EXPECT_EQ on doubles compares the bits' values: the same plane, not a close one.
      EXPECT_EQ(plane.w.x(), reference.w.x()) << k << " C " << c;
      EXPECT_EQ(plane.w.y(), reference.w.y()) << k << " C " << c;
      EXPECT_EQ(plane.w.z(), reference.w.z()) << k << " C " << c;
      EXPECT_EQ(plane.rho, reference.rho) << k << " C " << c;
    }
}

TEST(LinearSvc, RefusesWhatLibsvmRefuses) {
  const Labeled set = sample(30, 0, 0.05, 7);
  EXPECT_EQ(solve_linear_svc(set.points, set.positive, 0, 1e-3).w, Vec3::Zero());
  EXPECT_EQ(solve_linear_svc(set.points, set.positive, 1, 0).w, Vec3::Zero());
  EXPECT_EQ(solve_linear_svc(set.points, std::vector<char>(30, 1), 1, 1e-3).w, Vec3::Zero());
  EXPECT_EQ(libsvm_linear_svc(set.points, std::vector<char>(30, 1), 1, 1e-3).w, Vec3::Zero());
}
