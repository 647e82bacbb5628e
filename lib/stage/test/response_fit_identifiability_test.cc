// The response fit's identifiability check (the shared one, signal/identifiability.h): a model
// whose two gains enter only as their product determines the product, not the pair.
#include <gtest/gtest.h>

#include "stage/response_fit.h"
#include "tolerance.h"

namespace valvemap {
namespace {

TEST(ResponseFitIdentifiabilityTest, GainsSeenOnlyAsAProductAreNotDetermined) {
  // y = k1 k2 / (tau s + 1) u, noise-free, started at the truth (k1 k2 = 6, tau = 0.1 s) so the
  // optimum is the start: scaled by |k1| = 2 and |k2| = 3, d(k1 k2) = 3 x 2 dz1 + 2 x 3 dz2
  // vanishes along (1, -1) / sqrt(2).
  ResponseRecord record;
  record.name = "product";
  record.ts_s = 0.01;
  record.u.assign(200, 1.0);
  record.u[0] = 0.0;
  const ResponseModel model = [](std::span<const double> p, std::size_t) {
    return LtiResponse{{{p[0] * p[1]}, {p[2], 1.0}}, 0.0, 0.0};
  };
  record.y = SimulateRecord(record, model(std::vector<double>{2.0, 3.0, 0.1}, 0));
  const Expected<ResponseFit> fitted =
      FitResponse({record}, {{"k1", 2.0}, {"k2", 3.0}, {"tau_s", 0.1, 1e-3, 10.0}}, model);
  ASSERT_TRUE(fitted.has_value()) << fitted.error().message;
  const ResponseFit& fit = *fitted;
  EXPECT_FALSE(fit.identifiability.identifiable);
  EXPECT_EQ(fit.identifiability.unidentifiable, "+0.71 k1 -0.71 k2");
  EXPECT_FALSE(fit.uncertainty.has_value());  // never an error for what is not determined
  EXPECT_FALSE(fit.standard_errors.has_value());
}

}  // namespace
}  // namespace valvemap
