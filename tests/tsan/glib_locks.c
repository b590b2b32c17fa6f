/* GMutex and GCond on pthreads, preloaded into ThreadSanitizer runs (-Db_sanitize=thread).
 *
 * GLib >= 2.54 implements GMutex and GCond with futexes on Linux; ThreadSanitizer intercepts
 * pthreads, not futexes, so it sees no lock behind GST_OBJECT_LOCK and reports every access a
 * property lock orders as a race. Calls into GLib from GStreamer and our plugin go through the
 * PLT and reach these; GLib's own internal locking keeps its futexes, on mutexes no caller
 * outside GLib touches. A mutex's pthread_mutex_t is allocated on first use (GMutex holds a
 * pointer), as GLib's own pthread implementation does, so statically zeroed mutexes work. */
#define _GNU_SOURCE /* pthread_condattr_setclock, CLOCK_MONOTONIC under -std=c11 */
#include <errno.h>
#include <glib.h>
#include <pthread.h>
#include <stdlib.h>
#include <time.h>

static pthread_mutex_t *mutex_impl(GMutex *mutex) {
  pthread_mutex_t *impl = g_atomic_pointer_get(&mutex->p);
  if (G_UNLIKELY(impl == NULL)) {
    pthread_mutex_t *fresh = malloc(sizeof *fresh);
    pthread_mutex_init(fresh, NULL);
    if (!g_atomic_pointer_compare_and_exchange(&mutex->p, NULL, fresh)) {
      pthread_mutex_destroy(fresh);
      free(fresh);
    }
    impl = g_atomic_pointer_get(&mutex->p);
  }
  return impl;
}

void g_mutex_init(GMutex *mutex) {
  mutex->p = NULL;
}

void g_mutex_clear(GMutex *mutex) {
  pthread_mutex_t *impl = mutex->p;
  if (impl) {
    pthread_mutex_destroy(impl);
    free(impl);
  }
  mutex->p = NULL;
}

void g_mutex_lock(GMutex *mutex) {
  pthread_mutex_lock(mutex_impl(mutex));
}

void g_mutex_unlock(GMutex *mutex) {
  pthread_mutex_unlock(mutex_impl(mutex));
}

gboolean g_mutex_trylock(GMutex *mutex) {
  return pthread_mutex_trylock(mutex_impl(mutex)) == 0;
}

static pthread_cond_t *cond_impl(GCond *cond) {
  pthread_cond_t *impl = g_atomic_pointer_get(&cond->p);
  if (G_UNLIKELY(impl == NULL)) {
    pthread_cond_t *fresh = malloc(sizeof *fresh);
    pthread_condattr_t attr;
    pthread_condattr_init(&attr);
    pthread_condattr_setclock(&attr, CLOCK_MONOTONIC); /* g_cond_wait_until's clock */
    pthread_cond_init(fresh, &attr);
    pthread_condattr_destroy(&attr);
    if (!g_atomic_pointer_compare_and_exchange(&cond->p, NULL, fresh)) {
      pthread_cond_destroy(fresh);
      free(fresh);
    }
    impl = g_atomic_pointer_get(&cond->p);
  }
  return impl;
}

void g_cond_init(GCond *cond) {
  cond->p = NULL;
}

void g_cond_clear(GCond *cond) {
  pthread_cond_t *impl = cond->p;
  if (impl) {
    pthread_cond_destroy(impl);
    free(impl);
  }
  cond->p = NULL;
}

void g_cond_wait(GCond *cond, GMutex *mutex) {
  pthread_cond_wait(cond_impl(cond), mutex_impl(mutex));
}

gboolean g_cond_wait_until(GCond *cond, GMutex *mutex, gint64 end_time) {
  struct timespec ts = {.tv_sec = end_time / G_USEC_PER_SEC,
                        .tv_nsec = (end_time % G_USEC_PER_SEC) * 1000};
  return pthread_cond_timedwait(cond_impl(cond), mutex_impl(mutex), &ts) != ETIMEDOUT;
}

void g_cond_signal(GCond *cond) {
  pthread_cond_signal(cond_impl(cond));
}

void g_cond_broadcast(GCond *cond) {
  pthread_cond_broadcast(cond_impl(cond));
}
