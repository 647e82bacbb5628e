#include "base/summary.h"

#include <gtest/gtest.h>

namespace valvemap {
namespace {

// Every termination survives ToString -> TerminationFromString, and its text is the one
// documents' status fields write.
TEST(SummaryTest, TerminationRoundTripsThroughItsText) {
  const std::pair<Termination, const char*> expected[] = {
      {Termination::kConverged, "converged"},
      {Termination::kNoConvergence, "not_converged"},
      {Termination::kUnidentifiable, "unidentifiable"},
      {Termination::kNumericallyImpossible, "numerically_impossible"},
      {Termination::kFailed, "failed"},
  };
  for (const auto& [termination, text] : expected) {
    EXPECT_EQ(ToString(termination), text);
    EXPECT_EQ(TerminationFromString(text), termination) << text;
  }
  EXPECT_EQ(TerminationFromString("Converged"), std::nullopt);
  EXPECT_EQ(TerminationFromString(""), std::nullopt);
}

TEST(SummaryTest, BriefReportStatesWhatApplies) {
  Summary converged{Termination::kConverged, "Function tolerance reached", 12, 3.1e-4, 2.0e-6};
  EXPECT_EQ(converged.BriefReport(),
            "converged after 12 iterations, cost 3.1e-04 -> 2.0e-06: Function tolerance reached");
  EXPECT_TRUE(converged.IsSolutionUsable());

  const Summary one{Termination::kNoConvergence, "MAXEVAL_REACHED", 1, 9.0, 9.0};
  EXPECT_EQ(one.BriefReport(), "not converged after 1 iteration, cost 9.0e+00 -> 9.0e+00: MAXEVAL_REACHED");
  EXPECT_FALSE(one.IsSolutionUsable());

  // No iterations or cost (a design): the termination and the reason only.
  const Summary design{Termination::kNumericallyImpossible, "the reference loop is unstable", {}, {}, {}};
  EXPECT_EQ(design.BriefReport(), "numerically impossible: the reference loop is unstable");
  EXPECT_FALSE(design.IsSolutionUsable());

  converged.message.clear();
  EXPECT_EQ(converged.BriefReport(), "converged after 12 iterations, cost 3.1e-04 -> 2.0e-06");
  EXPECT_EQ(Summary{}.BriefReport(), "failed");
  EXPECT_FALSE(Summary{}.IsSolutionUsable());
}

}  // namespace
}  // namespace valvemap
