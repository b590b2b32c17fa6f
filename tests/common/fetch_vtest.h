// Fetches OpenCV's vtest.avi with scripts/fetch-vtest.sh (shared by the real-footage test and
// the compare benchmark).
#pragma once

#include <glib.h>
#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace divertrack_test {

// Runs `script DIR`; true with *video set when DIR/vtest.avi is there, false (after saying why,
// with `who` in front) when the video cannot be had.
inline bool FetchVtest(const std::string &script, const std::string &dir, const char *who,
                       std::string *video) {
  const char *argv[] = {script.c_str(), dir.c_str(), nullptr};
  gint status = 0;
  GError *err = nullptr;
  if (!g_spawn_sync(nullptr, const_cast<gchar **>(argv), nullptr, G_SPAWN_CHILD_INHERITS_STDIN,
                    nullptr, nullptr, nullptr, nullptr, &status, &err)) {
    fprintf(stderr, "%s: cannot run %s: %s; skipping\n", who, script.c_str(), err->message);
    g_clear_error(&err);
    return false;
  }
  if (!g_spawn_check_wait_status(status, nullptr)) {
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    fprintf(stderr, "%s: vtest.avi cannot be had (%s exited %d); skipping\n", who, script.c_str(),
            code);
    return false;
  }
  *video = dir + "/vtest.avi";
  return true;
}

}  // namespace divertrack_test
