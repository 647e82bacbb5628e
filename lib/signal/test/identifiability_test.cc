// The shared identifiability check (signal/identifiability.h) on Jacobians whose singular values
// and null directions are known analytically.
#include "signal/identifiability.h"

#include <gtest/gtest.h>

#include "tolerance.h"

namespace valvemap {
namespace {

using testing::IsNearRelative;

TEST(IdentifiabilityTest, ProportionalColumnsAreNotSeparableAlongTheirNullDirection) {
  // Columns a and b with a = 2 b: J (1, -2) = 0, the weak direction (-1, 2) / sqrt(5) with its
  // largest component positive.
  Eigen::MatrixXd j(3, 2);
  j << 2, 1, 4, 2, 6, 3;
  const Identifiability id = CheckIdentifiability(j.transpose() * j, {"a", "b"});
  EXPECT_FALSE(id.identifiable);
  EXPECT_EQ(id.unidentifiable, "-0.45 a +0.89 b");
  EXPECT_LT(id.reciprocal_condition, kMinReciprocalCondition);
  ASSERT_EQ(id.weakest.size(), 2u);
  constexpr double kEigenTolerance = 1e-12;  // a 2 x 2 symmetric eigenproblem: round-off only
  EXPECT_TRUE(IsNearRelative(id.weakest[0], -1.0 / std::sqrt(5.0), kEigenTolerance, "weakest a"));
  EXPECT_TRUE(IsNearRelative(id.weakest[1], 2.0 / std::sqrt(5.0), kEigenTolerance, "weakest b"));
  // The other singular value: |J| = sqrt(5 x 14) for the rank-one J.
  EXPECT_TRUE(IsNearRelative(id.singular_values[0], std::sqrt(70.0), kEigenTolerance, "sigma_1"));
}

TEST(IdentifiabilityTest, OrthogonalColumnsAreDeterminedWithTheirNormsAsSingularValues) {
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(4, 3);
  j(0, 0) = 3.0;
  j(1, 1) = 2.0;
  j(2, 2) = 1e-3;
  const Identifiability id = CheckIdentifiability(j.transpose() * j, {"x", "y", "z"});
  EXPECT_TRUE(id.identifiable);
  EXPECT_TRUE(id.unidentifiable.empty());
  constexpr double kEigenTolerance = 1e-9;  // sqrt of eigenvalues known to ~1e-16 of the largest
  EXPECT_TRUE(IsNearRelative(id.singular_values[0], 3.0, kEigenTolerance, "sigma_1"));
  EXPECT_TRUE(IsNearRelative(id.singular_values[2], 1e-3, kEigenTolerance, "sigma_3"));
  EXPECT_TRUE(IsNearRelative(id.reciprocal_condition, 1e-3 / 3.0, kEigenTolerance, "ratio"));
}

}  // namespace
}  // namespace valvemap
