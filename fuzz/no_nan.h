// The check the recording harnesses share: a recording the readers accepted holds no NaN sample
// (a NaN cell drops its row, or fails under --strict). A violation traps, which libFuzzer reports
// as a finding with its input.
#pragma once

#include <cmath>

#include "base/error.h"
#include "log/recording.h"

inline void TrapOnNan(const valvemap::Expected<valvemap::Recording>& recording) {
  if (!recording) return;
  for (const valvemap::Column& column : recording->columns) {
    for (double value : column.values) {
      if (std::isnan(value)) __builtin_trap();
    }
  }
}
