#include "control/line_output.h"

#include <pthread.h>
#include <sys/stat.h>

#include <cerrno>
#include <csignal>
#include <ctime>

namespace divertrack {

LineOutput::~LineOutput() {
  Close();
}

void LineOutput::Attach(FILE *file, bool owned) {
  Close();
  file_ = file;
  owned_ = owned;
  struct stat st {};
  // When in doubt, guard: the guard only costs a few system calls per line.
  may_raise_sigpipe_ =
      file && (::fstat(::fileno(file), &st) != 0 || S_ISFIFO(st.st_mode) || S_ISSOCK(st.st_mode));
}

void LineOutput::Close() {
  if (file_) {
    if (owned_)
      std::fclose(file_);
    else
      std::fflush(file_);
  }
  file_ = nullptr;
  owned_ = false;
}

int LineOutput::WriteOrShut(const char *data, size_t size) {
  errno = 0;
  if (std::fwrite(data, 1, size, file_) == size && std::fflush(file_) == 0)
    return 0;
  const int err = errno ? errno : EIO;
  // Shut. The failed write has dropped the buffer (glibc and musl both do), so neither
  // fclose nor exit()'s flush of stdout writes to the dead reader again.
  if (owned_)
    std::fclose(file_);
  file_ = nullptr;
  owned_ = false;
  return err;
}

int LineOutput::Write(const char *data, size_t size) {
  if (!file_)
    return 0;
  if (!may_raise_sigpipe_)
    return WriteOrShut(data, size);
  sigset_t sigpipe, old_mask;
  sigemptyset(&sigpipe);
  sigaddset(&sigpipe, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &sigpipe, &old_mask);
  const int err = WriteOrShut(data, size);
  // With SIGPIPE unblocked before, none could be pending here but the one the write raised.
  // A caller that blocks SIGPIPE itself handles what is pending: left alone.
  if (err == EPIPE && !sigismember(&old_mask, SIGPIPE)) {
    const timespec no_wait{};
    while (sigtimedwait(&sigpipe, nullptr, &no_wait) < 0 && errno == EINTR) {
    }
  }
  pthread_sigmask(SIG_SETMASK, &old_mask, nullptr);
  return err;
}

}  // namespace divertrack
