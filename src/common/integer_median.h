// The median of non-negative integers (block sums of pixels), exactly, by a search on the
// value: the median is the smallest value that at least half of them do not exceed, and
// counting how many do not exceed a value is one vectorised pass. From a good guess (the
// row above's level, the last frame's) a few passes find it, cheaper than a histogram (alike
// values, as flat water gives, make a histogram's increments wait on each other) or a
// selection.
#pragma once

#include <cstdint>

namespace divertrack {

// The element of rank n / 2 (the upper median for even n) of values[0..n); 0 for n <= 0.
// hint: a guess, which only changes how many passes it takes (about 2 log2 of its error).
// Allocates nothing.
uint32_t IntegerMedian(const uint32_t *values, int n, uint32_t hint = 0);

// How many of values[0..n) are at most bound.
int CountAtMost(const uint32_t *values, int n, uint32_t bound);

}  // namespace divertrack
