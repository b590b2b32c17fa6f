// The compare run's outputs: one Markdown body (printed, and the measured part of
// docs/performance.md), a JSON record and a plot.
#pragma once

#include <string>

#include "results.h"

namespace compare {

// Tables and the target check, Markdown; `png` is the plot's path as the page links it.
std::string MeasuredMarkdown(const Report &report, const std::string &png);
bool WriteJson(const Report &report, const std::string &path);
// ns per frame of every method on every frame set, log scale.
bool DrawPlot(const Report &report, const std::string &path);

}  // namespace compare
