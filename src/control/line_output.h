// The JSON-lines output (a file or stdout), written and flushed a line at a time. Writing to
// a pipe or socket whose reader has gone gives EPIPE, never SIGPIPE, without touching the
// process's signal disposition: around such a write SIGPIPE is blocked in the writing thread
// only, and the one the write raised is consumed before unblocking. After the first failed
// write the output is shut, so a dead reader costs nothing more.
#pragma once

#include <cstddef>
#include <cstdio>

namespace divertrack {

class LineOutput {
 public:
  LineOutput() = default;
  ~LineOutput();
  LineOutput(const LineOutput &) = delete;
  LineOutput &operator=(const LineOutput &) = delete;

  // Takes `file` (nullptr: no output); `owned`: fclose()d by Close(), else only flushed.
  void Attach(FILE *file, bool owned);
  void Close();

  // Writes and flushes one line. Returns 0, or the errno of the write that failed and shut
  // the output (later calls write nothing and return 0).
  int Write(const char *data, size_t size);

 private:
  int WriteOrShut(const char *data, size_t size);

  FILE *file_ = nullptr;
  bool owned_ = false;
  bool may_raise_sigpipe_ = false;  // a pipe or a socket: only those raise SIGPIPE
};

}  // namespace divertrack
