/* flexride — FFTW planning for every module (src/core/fftw_plan.c): the planner
 * is not thread-safe, so every plan is made and destroyed through these.
 * Estimate-mode plans (FFTW_ESTIMATE): no timing, so the same plan, and the
 * same rounding, on every run. */
#ifndef FR_CORE_FFTW_PLAN_H
#define FR_CORE_FFTW_PLAN_H

#include <fftw3.h>

fftw_plan fr__fftw_plan_r2c(int n, double *in, fftw_complex *out);
fftw_plan fr__fftw_plan_c2r(int n, fftw_complex *in, double *out);
void fr__fftw_destroy(fftw_plan p);

#endif
