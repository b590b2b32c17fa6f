// The speed targets, checked against what this run measured.
#pragma once

#include <string>
#include <vector>

#include "results.h"

namespace compare {

struct TargetCheck {
  std::string target;    // what is asked
  std::string where;     // which frames / which path
  std::string measured;  // the figure, with its unit
  bool met = false;
};

std::vector<TargetCheck> CheckTargets(const Report &report);

// The row measuring `method` on frame set `set`, or null.
const Row *FindRow(const Report &report, const std::string &set, const std::string &method);

}  // namespace compare
