#include "memory_growth.h"

#include <unistd.h>

#include <cstdio>

#include "measure_set.h"
#include "pipeline_run.h"

namespace compare {

long ResidentKiB() {
  long pages_total = 0, pages_resident = 0;
  FILE *f = std::fopen("/proc/self/statm", "r");
  if (!f)
    return -1;
  const int got = std::fscanf(f, "%ld %ld", &pages_total, &pages_resident);
  std::fclose(f);
  return got == 2 ? pages_resident * (sysconf(_SC_PAGESIZE) / 1024) : -1;
}

MemoryCheck MeasureMemoryGrowth(const FrameSet &set, const std::vector<long> &checkpoints) {
  MemoryCheck m;
  PipelineRun run(set.i420, set.fps, kFusedChain, kFusedChainSections);
  for (long c : checkpoints) {
    run.Push(c - run.pushed());
    run.Drain();
    m.rss_kib.push_back({c, ResidentKiB()});
  }
  run.Finish();
  return m;
}

}  // namespace compare
