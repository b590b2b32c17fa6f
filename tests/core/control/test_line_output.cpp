// The JSON-lines output: lines are flushed one at a time, and a pipe whose reader has gone
// gives EPIPE, not SIGPIPE, with the signal disposition and the thread's mask untouched.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <string>

#include "control/line_output.h"

using divertrack::LineOutput;

namespace {

bool SigpipeBlocked() {
  sigset_t mask;
  pthread_sigmask(SIG_BLOCK, nullptr, &mask);
  return sigismember(&mask, SIGPIPE) == 1;
}

bool SigpipePending() {
  sigset_t pending;
  sigpending(&pending);
  return sigismember(&pending, SIGPIPE) == 1;
}

// The write end of a pipe whose read end is closed.
FILE *DeadPipe() {
  int fds[2];
  if (pipe(fds) != 0)
    return nullptr;
  close(fds[0]);
  return fdopen(fds[1], "w");
}

}  // namespace

TEST(LineOutput, WritesAndFlushesEachLine) {
  FILE *f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  LineOutput out;
  out.Attach(f, false);
  const std::string line = "{\"frame\": 0}\n";
  EXPECT_EQ(out.Write(line.data(), line.size()), 0);
  // Flushed: visible through the descriptor without closing.
  char buf[64] = {};
  EXPECT_EQ(pread(fileno(f), buf, sizeof(buf), 0), ssize_t(line.size()));
  EXPECT_EQ(std::string(buf), line);
  out.Close();
  std::fclose(f);
}

TEST(LineOutput, NoOutputWritesNothing) {
  LineOutput out;
  out.Attach(nullptr, false);
  EXPECT_EQ(out.Write("x\n", 2), 0);
}

TEST(LineOutput, APipeWithoutReaderGivesEpipeNotASignal) {
  // The default disposition kills the process on SIGPIPE: the test would die, not fail.
  std::signal(SIGPIPE, SIG_DFL);
  FILE *f = DeadPipe();
  ASSERT_NE(f, nullptr);
  LineOutput out;
  out.Attach(f, true);
  const std::string line = "{\"frame\": 0}\n";
  EXPECT_EQ(out.Write(line.data(), line.size()), EPIPE);
  // Shut after the failure: no further write, no further error.
  EXPECT_EQ(out.Write(line.data(), line.size()), 0);
  EXPECT_FALSE(SigpipePending());
  EXPECT_FALSE(SigpipeBlocked());
  EXPECT_EQ(std::signal(SIGPIPE, SIG_DFL), SIG_DFL);  // nobody installed a handler
}

TEST(LineOutput, LeavesSomeoneElsesPendingSigpipe) {
  sigset_t sigpipe, old_mask;
  sigemptyset(&sigpipe);
  sigaddset(&sigpipe, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &sigpipe, &old_mask);
  pthread_kill(pthread_self(), SIGPIPE);
  ASSERT_TRUE(SigpipePending());
  FILE *f = DeadPipe();
  ASSERT_NE(f, nullptr);
  LineOutput out;
  out.Attach(f, true);
  EXPECT_EQ(out.Write("x\n", 2), EPIPE);
  EXPECT_TRUE(SigpipePending());
  EXPECT_TRUE(SigpipeBlocked());  // the caller's mask is restored as it was
  const timespec no_wait{};
  EXPECT_EQ(sigtimedwait(&sigpipe, nullptr, &no_wait), SIGPIPE);
  pthread_sigmask(SIG_SETMASK, &old_mask, nullptr);
}
