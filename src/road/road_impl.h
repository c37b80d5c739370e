/* flexride road — private structures shared by the files of src/road/. */
#ifndef FR_ROAD_IMPL_H
#define FR_ROAD_IMPL_H

#include <stddef.h>

#include "flexride/road.h"

#define FR__ROAD_N0 0.1 /* ISO 8608 reference spatial frequency, cycles/m */
#define FR__PI 3.14159265358979323846

typedef enum fr__road_kind {
  FR__ROAD_POWER = 0,   /* G_d(n) = gd0 (n/n0)^-w, n0 = 0.1 */
  FR__ROAD_TABLE = 1,   /* tabulated G_d(n), log-log interpolation, 0 outside */
  FR__ROAD_MEASURED = 2 /* a measured profile; G_d from its Welch estimate (as a table) */
} fr__road_kind;

struct fr_road {
  fr__road_kind kind;
  char *spec;
  double gd0; /* G_d(n0), one-sided n-form, m^3 (power law; fitted for tables) */
  double w;   /* waviness (power law; fitted for tables) */
  char cls;   /* ISO class letter used for the coherence preset */
  size_t ntab;
  double *tab_logn, *tab_logg; /* natural logs of n and G_d */
  fr_road_profile *profile;    /* measured roads */
  char convention[200];
  char description[400];
};

struct fr_road_profile {
  size_t n;
  int ntracks;
  double x0, dx;
  double *z[2]; /* z[1] == z[0] storage shared when single track? no: z[1] NULL */
};

/* Read a tabulated PSD CSV ("n_cpm,gd_m3"); fills r->tab_*. */
int fr__road_read_psd_table(const char *path, fr_road *r, fr_error *err);
/* Least-squares fit of log G = log gd0 - w log(n/n0) over points (log n, log G),
 * weights optional (NULL = equal); fix_w2 fits gd0 with w = 2. */
void fr__road_fit_power(const double *logn, const double *logg, const double *weight, size_t m,
                        int fix_w2, double *gd0, double *w);
/* Peek at a CSV header: 1 if it is a PSD table, 0 a profile, <0 error. */
int fr__road_csv_kind(const char *path, fr_error *err);

/* FFTW plans are made through the process-wide planner lock. */
#include "core/fftw_plan.h"

#endif
