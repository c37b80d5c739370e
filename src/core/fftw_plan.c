/* flexride — FFTW planning and plan destruction behind one process-wide lock.
 * FFTW's planner is not thread-safe (only fftw_execute is), and several
 * modules plan transforms from threads: road synthesis and Welch estimates,
 * the comfort module's FFT weighting, each made per thread or per case when a
 * study runs cases in parallel. A pthread mutex rather than an OpenMP critical
 * section, so that callers' own threads are covered too. */
#include <pthread.h>

#include "core/fftw_plan.h"

static pthread_mutex_t g_planner = PTHREAD_MUTEX_INITIALIZER;

fftw_plan fr__fftw_plan_r2c(int n, double *in, fftw_complex *out) {
  pthread_mutex_lock(&g_planner);
  fftw_plan p = fftw_plan_dft_r2c_1d(n, in, out, FFTW_ESTIMATE);
  pthread_mutex_unlock(&g_planner);
  return p;
}

fftw_plan fr__fftw_plan_c2r(int n, fftw_complex *in, double *out) {
  pthread_mutex_lock(&g_planner);
  fftw_plan p = fftw_plan_dft_c2r_1d(n, in, out, FFTW_ESTIMATE);
  pthread_mutex_unlock(&g_planner);
  return p;
}

void fr__fftw_destroy(fftw_plan p) {
  if (!p) return;
  pthread_mutex_lock(&g_planner);
  fftw_destroy_plan(p);
  pthread_mutex_unlock(&g_planner);
}
