// The thesis's corner plants as a valve-plant document, for the tests that design a controller.
#pragma once

#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "stage/thesis_parameters.h"

namespace valvemap::testing {

// The thesis's corner plants (eqs 2.37-2.38) as a valve-plant document.
inline std::string ThesisPlantDocument() {
  const nlohmann::json denominator(
      std::vector<double>(std::begin(thesis::kCornerDenominator), std::end(thesis::kCornerDenominator)));
  nlohmann::json document = {
      {"schema", "valvemap/valve-plant/1"},
      {"corners",
       {{{"name", "high"}, {"numerator", {thesis::kHighCornerGain_m_per_V_s3}}, {"denominator", denominator}},
        {{"name", "low"}, {"numerator", {thesis::kLowCornerGain_m_per_V_s3}}, {"denominator", denominator}}}}};
  return document.dump();
}

}  // namespace valvemap::testing
