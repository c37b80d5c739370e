/* flexride comfort — plans, workspaces and the evaluation of one signal:
 * the weighting (biquad cascade or FFT) and every clause-6 metric in one pass.
 * No allocation in evaluate/push; FFTW plans live in the workspace. */
#include <fftw3.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "comfort/comfort_impl.h"
#include "core/core.h"
#include "core/fftw_plan.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

void fr_comfort_options_init(fr_comfort_options *opt) {
  memset(opt, 0, sizeof *opt);
  opt->method = FR_COMFORT_IIR;
  opt->lead_in_s = 0.0;
  opt->allow_impossible = 0;
  opt->tau_s = 1.0;
}

/* Lowest rate for the FFT realisation: every toleranced band below ft4 must
 * lie below Nyquist (the FFT weighting is exact there). */
static double fft_min_fs(fr_weighting w) {
  if (w == FR_WEIGHT_NONE) return 0;
  double top = w == FR_WEIGHT_WF ? pow(10.0, -0.1) : pow(10.0, 2.1);
  double fs = 2 * top;
  double mag = pow(10.0, floor(log10(fs)) - 1);
  return ceil(fs / mag) * mag;
}

int fr_comfort_plan_new(fr_weighting w, double fs, const fr_comfort_options *opt_in,
                        fr_comfort_plan **out, fr_error *err) {
  *out = NULL;
  fr_comfort_options opt;
  if (opt_in)
    opt = *opt_in;
  else
    fr_comfort_options_init(&opt);
  if (opt.tau_s == 0) opt.tau_s = 1.0;
  if ((unsigned)w >= FR_WEIGHTING_COUNT)
    return fr_error_set(err, FR_EINVAL, "unknown weighting %d", (int)w);
  if (!(isfinite(fs) && fs > 0))
    return fr_error_set(err, FR_EINPUT, "sampling rate must be a positive finite number (got %g Hz)",
                        fs);
  if (opt.method != FR_COMFORT_IIR && opt.method != FR_COMFORT_FFT)
    return fr_error_set(err, FR_EINPUT, "unknown comfort method %d (expected iir or fft)",
                        (int)opt.method);
  if (!(isfinite(opt.lead_in_s) && opt.lead_in_s >= 0))
    return fr_error_set(err, FR_EINPUT, "lead-in must be a non-negative number of seconds (got %g)",
                        opt.lead_in_s);
  if (!(isfinite(opt.tau_s) && opt.tau_s > 0))
    return fr_error_set(err, FR_EINPUT,
                        "running r.m.s. integration time must be positive (got %g s)", opt.tau_s);
  /* sizes derived from the rate must stay representable, and the window's ring
   * (8 bytes a sample, per workspace) affordable: a 4-row CSV with a 1 ns time
   * step took 8 GB and 36 s before (found while fuzzing the CSV reader). */
  if (opt.tau_s * fs > 1e8)
    return fr_error_set(err, FR_EINPUT,
                        "running r.m.s. window of %g samples is too long (tau %g s at %g Hz "
                        "would need %.3g GB per workspace, the limit is 1e8 samples)",
                        opt.tau_s * fs, opt.tau_s, fs, opt.tau_s * fs * 8e-9);
  if (opt.lead_in_s * fs > 1e15)
    return fr_error_set(err, FR_EINPUT, "lead-in of %g samples is too long", opt.lead_in_s * fs);
  fr_weighting_params p;
  fr_weighting_params_get(w, &p);
  unsigned warn = 0;
  if (isfinite(p.f2) && p.f2 >= 0.5 * fs) {
    if (!opt.allow_impossible) {
      double need = opt.method == FR_COMFORT_FFT ? fft_min_fs(w) : fr_weighting_min_fs(w);
      return fr_error_set(err, FR_EINPUT,
                          "weighting %s cannot be realised at %g Hz: its %g Hz low-pass lies at or "
                          "above the Nyquist frequency %g Hz (sample at %g Hz or more, or allow an "
                          "incomplete weighting with --allow-impossible)",
                          fr_weighting_name(w), fs, p.f2, 0.5 * fs, need);
    }
    warn |= FR_COMFORT_WARN_IMPOSSIBLE;
  }
  fr_comfort_plan *pl = fr__calloc(1, sizeof *pl);
  if (!pl) return fr_error_set(err, FR_ENOMEM, "out of memory (comfort plan)");
  pl->w = w;
  pl->fs = fs;
  pl->opt = opt;
  pl->nsec = fr__design_cascade(w, fs, pl->bq, &pl->max_err);
  if (opt.method == FR_COMFORT_IIR) {
    if (!fr__within_iso8041(w, fs, pl->bq, pl->nsec)) {
      warn |= FR_COMFORT_WARN_FS_LOW;
      pl->min_fs = fr_weighting_min_fs(w);
    }
  } else {
    double need = fft_min_fs(w);
    if (fs < need) {
      warn |= FR_COMFORT_WARN_FS_LOW;
      pl->min_fs = need;
    }
  }
  pl->warnings = warn;
  pl->lead_in = (size_t)llround(opt.lead_in_s * fs);
  double L = round(opt.tau_s * fs);
  pl->window = L < 1 ? 1 : (size_t)L;
  pl->alpha = -expm1(-1.0 / (opt.tau_s * fs));
  *out = pl;
  return FR_OK;
}

void fr_comfort_plan_free(fr_comfort_plan *p) { fr__free(p); }
unsigned fr_comfort_plan_warnings(const fr_comfort_plan *p) { return p->warnings; }
double fr_comfort_plan_fs(const fr_comfort_plan *p) { return p->fs; }
fr_weighting fr_comfort_plan_weighting(const fr_comfort_plan *p) { return p->w; }

void fr_comfort_plan_response(const fr_comfort_plan *p, double f_hz, double *re, double *im) {
  double complex h = 1.0;
  if (p->opt.method == FR_COMFORT_FFT) {
    fr_weighting_response(p->w, f_hz, re, im);
    return;
  }
  for (int i = 0; i < p->nsec; i++) h *= fr__biquad_eval(&p->bq[i], f_hz, p->fs);
  if (re) *re = creal(h);
  if (im) *im = cimag(h);
}

/* ------------------------------------------------------------- workspace */

/* Smallest n >= want of the form 2^a 3^b 5^c 7^d (FFTW is fast on those). */
static size_t good_size(size_t want) {
  size_t best = 1;
  while (best < want) best <<= 1;
  for (size_t p7 = 1; p7 < best; p7 *= 7)
    for (size_t p5 = p7; p5 < best; p5 *= 5)
      for (size_t p3 = p5; p3 < best; p3 *= 3) {
        size_t v = p3;
        while (v < want) v <<= 1;
        if (v < best) best = v;
      }
  return best;
}

void fr_comfort_workspace_free(fr_comfort_workspace *ws) {
  if (!ws) return;
  fr__fftw_destroy((fftw_plan)ws->fwd);
  fr__fftw_destroy((fftw_plan)ws->inv);
  if (ws->buf) fftw_free(ws->buf);
  if (ws->spec) fftw_free(ws->spec);
  fr__free(ws->hbin);
  fr__free(ws->ring);
  fr__free(ws);
}

/* Samples of zero padding for the FFT realisation: the weighting's impulse
 * response must decay by 1e-10 before it wraps around onto the record. */
static size_t fft_padding(const fr_comfort_plan *p) {
  double rate = fr__slowest_decay(p->w);
  if (rate <= 0) return 0;
  return (size_t)ceil(log(1e10) / rate * p->fs) + 16;
}

int fr_comfort_workspace_new(const fr_comfort_plan *p, size_t max_n, fr_comfort_workspace **out,
                             fr_error *err) {
  *out = NULL;
  fr_comfort_workspace *ws = fr__calloc(1, sizeof *ws);
  if (!ws) return fr_error_set(err, FR_ENOMEM, "out of memory (comfort workspace)");
  ws->plan = p;
  ws->max_n = max_n;
  ws->ring = fr__calloc(p->window, sizeof *ws->ring);
  ws->ring_cap = p->window;
  if (!ws->ring) {
    fr_comfort_workspace_free(ws);
    return fr_error_set(err, FR_ENOMEM, "out of memory (running r.m.s. window)");
  }
  if (p->opt.method == FR_COMFORT_FFT) {
    if (max_n < 2) {
      fr_comfort_workspace_free(ws);
      return fr_error_set(err, FR_EINVAL, "FFT workspace needs a maximum length of at least 2");
    }
    size_t pad = fft_padding(p);
    size_t n = good_size(max_n + pad);
    if (n > (size_t)0x7fffffff) {
      fr_comfort_workspace_free(ws);
      return fr_error_set(err, FR_ELIMIT, "signal too long for the FFT realisation (%zu points)", n);
    }
    size_t nc = n / 2 + 1;
    ws->nfft = n;
    ws->buf = fftw_malloc(n * sizeof(double));
    ws->spec = fftw_malloc(nc * sizeof(fftw_complex));
    ws->hbin = fr__malloc(nc * sizeof(fftw_complex));
    if (!ws->buf || !ws->spec || !ws->hbin) {
      fr_comfort_workspace_free(ws);
      return fr_error_set(err, FR_ENOMEM, "out of memory (FFT buffers of %zu points)", n);
    }
    ws->fwd = fr__fftw_plan_r2c((int)n, ws->buf, (fftw_complex *)ws->spec);
    ws->inv = fr__fftw_plan_c2r((int)n, (fftw_complex *)ws->spec, ws->buf);
    if (!ws->fwd || !ws->inv) {
      fr_comfort_workspace_free(ws);
      return fr_error_set(err, FR_ENUMERIC, "FFTW could not plan a transform of %zu points", n);
    }
    /* H at the bins, 1/n folded in (FFTW transforms are unnormalised) */
    fftw_complex *h = (fftw_complex *)ws->hbin;
    for (size_t k = 0; k < nc; k++) {
      double re, im;
      fr_weighting_response(p->w, (double)k * p->fs / (double)n, &re, &im);
      h[k][0] = re / (double)n;
      h[k][1] = im / (double)n;
    }
    /* a real signal has a real Nyquist bin: keep the part c2r uses */
    if (n % 2 == 0) h[nc - 1][1] = 0;
  }
  ws->plan = p;
  fr_comfort_stream_reset(p, ws, NULL);
  *out = ws;
  return FR_OK;
}

/* ------------------------------------------------------------- metrics */

int fr_comfort_stream_reset(const fr_comfort_plan *p, fr_comfort_workspace *ws, fr_error *err) {
  if (!p || !ws) return fr_error_set(err, FR_EINVAL, "comfort stream reset: NULL argument");
  /* a workspace serves any IIR plan whose window fits; FFT buffers belong to
   * the plan they were made for */
  if (p != ws->plan && (p->window > ws->ring_cap || p->opt.method == FR_COMFORT_FFT ||
                        ws->plan->opt.method == FR_COMFORT_FFT))
    return fr_error_set(err, FR_EINVAL, "comfort workspace was built for another plan");
  ws->plan = p;
  memset(ws->z, 0, sizeof ws->z);
  memset(&ws->acc, 0, sizeof ws->acc);
  memset(ws->ring, 0, p->window * sizeof *ws->ring);
  return FR_OK;
}

/* One weighted sample y (raw input x) into the accumulators. */
static inline void acc_step(fr__acc *a, double *ring, size_t window, double alpha, double x,
                            double y) {
  double y2 = y * y;
  a->n++;
  a->sum2 += y2;
  a->sum4 += y2 * y2;
  a->sum2_raw += x * x;
  double ay = fabs(y);
  if (ay > a->peak) a->peak = ay;
  double ax = fabs(x);
  if (ax > a->peak_raw) a->peak_raw = ax;
  a->lin_sum += y2 - ring[a->ring_pos];
  ring[a->ring_pos] = y2;
  if (++a->ring_pos == window) {
    /* recompute the window sum exactly once per window: no drift from the
     * running add/subtract over millions of samples */
    double s = 0;
    for (size_t i = 0; i < window; i++) s += ring[i];
    a->lin_sum = s;
    a->ring_pos = 0;
  }
  if (a->lin_sum > a->lin_max) a->lin_max = a->lin_sum;
  a->exp_y += alpha * (y2 - a->exp_y);
  if (a->exp_y > a->exp_max) a->exp_max = a->exp_y;
}

static int check_finite(const double *a, size_t n, size_t offset, fr_error *err) {
  for (size_t i = 0; i < n; i++) {
    if (!isfinite(a[i]))
      return fr_error_set(err, FR_EINPUT, "sample %zu is not finite", offset + i);
    /* a^4 (VDV) of the weighted signal must not overflow */
    if (fabs(a[i]) > FR_COMFORT_MAX_ABS)
      return fr_error_set(err, FR_EINPUT, "sample %zu (%g) is out of range (|a| > %g)", offset + i,
                          a[i], FR_COMFORT_MAX_ABS);
  }
  return FR_OK;
}

static inline double cascade_step(const fr__biquad *bq, int nsec, double (*z)[2], double x) {
  for (int s = 0; s < nsec; s++) {
    /* transposed direct form II */
    double y = bq[s].b0 * x + z[s][0];
    z[s][0] = bq[s].b1 * x - bq[s].a1 * y + z[s][1];
    z[s][1] = bq[s].b2 * x - bq[s].a2 * y;
    x = y;
  }
  return x;
}

int fr_comfort_stream_push(fr_comfort_workspace *ws, const double *a, size_t n, fr_error *err) {
  const fr_comfort_plan *p = ws->plan;
  if (p->opt.method != FR_COMFORT_IIR)
    return fr_error_set(err, FR_EINVAL, "streaming needs the iir method");
  int rc = check_finite(a, n, ws->acc.pushed, err);
  if (rc) return rc;
  const int nsec = p->nsec;
  fr__biquad bq[FR__MAX_SECTIONS];
  memcpy(bq, p->bq, sizeof bq);
  double z[FR__MAX_SECTIONS][2];
  memcpy(z, ws->z, sizeof z);
  size_t i = 0;
  /* lead-in: filters run, metrics do not */
  while (i < n && ws->acc.pushed < p->lead_in) {
    cascade_step(bq, nsec, z, a[i]);
    i++;
    ws->acc.pushed++;
  }
  fr__acc acc = ws->acc;
  for (; i < n; i++) {
    double y = cascade_step(bq, nsec, z, a[i]);
    acc_step(&acc, ws->ring, p->window, p->alpha, a[i], y);
    acc.pushed++;
  }
  ws->acc = acc;
  memcpy(ws->z, z, sizeof z);
  return FR_OK;
}

static void add_warning(fr_comfort_metrics *m, unsigned bit, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

#include <stdarg.h>
static void add_warning(fr_comfort_metrics *m, unsigned bit, const char *fmt, ...) {
  m->warnings |= bit;
  if (m->nwarnings >= FR_COMFORT_MAX_WARNINGS) return;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(m->warning_text[m->nwarnings++], FR_COMFORT_WARNING_TEXT, fmt, ap);
  va_end(ap);
}

static void fill_metrics(const fr_comfort_plan *p, const fr__acc *a, fr_comfort_metrics *m) {
  memset(m, 0, sizeof *m);
  m->weighting = p->w;
  m->method = p->opt.method;
  m->fs = p->fs;
  m->n = a->n;
  double n = (double)a->n, dt = 1.0 / p->fs;
  m->duration_s = n * dt;
  m->a_w = n > 0 ? sqrt(a->sum2 / n) : 0;
  m->rms_unweighted = n > 0 ? sqrt(a->sum2_raw / n) : 0;
  m->peak_weighted = a->peak;
  m->peak_unweighted = a->peak_raw;
  m->mtvv_linear = sqrt(a->lin_max / (double)p->window);
  m->mtvv_exponential = sqrt(a->exp_max);
  m->vdv = pow(a->sum4 * dt, 0.25);
  m->msdv = sqrt(a->sum2 * dt);
  if (m->a_w > 0) {
    m->crest_factor = m->peak_weighted / m->a_w;
    m->mtvv_ratio = m->mtvv_linear / m->a_w;
    m->vdv_ratio = m->vdv / (m->a_w * pow(m->duration_s, 0.25));
  } else {
    m->crest_factor = NAN;
    m->mtvv_ratio = NAN;
    m->vdv_ratio = NAN;
  }
  m->mtvv_ratio_exceeded = m->mtvv_ratio > FR_COMFORT_MTVV_RATIO_LIMIT;
  m->vdv_ratio_exceeded = m->vdv_ratio > FR_COMFORT_VDV_RATIO_LIMIT;
  m->min_fs = p->min_fs;
  const char *wn = fr_weighting_name(p->w);
  if (p->warnings & FR_COMFORT_WARN_IMPOSSIBLE) {
    fr_weighting_params q;
    fr_weighting_params_get(p->w, &q);
    add_warning(m, FR_COMFORT_WARN_IMPOSSIBLE,
                "%s realised without its %g Hz low-pass, which lies above the Nyquist frequency "
                "%g Hz (allowed by the caller)",
                wn, q.f2, 0.5 * p->fs);
  }
  if (p->warnings & FR_COMFORT_WARN_FS_LOW)
    add_warning(m, FR_COMFORT_WARN_FS_LOW,
                "sampling rate %g Hz is too low for the %s %s realisation to meet the ISO 8041-1 "
                "tolerance; use %g Hz or more",
                p->fs, wn, p->opt.method == FR_COMFORT_FFT ? "fft" : "iir", p->min_fs);
  if (m->duration_s < p->opt.tau_s)
    add_warning(m, FR_COMFORT_WARN_SHORT,
                "record of %g s is shorter than the running r.m.s. integration time %g s: the "
                "MTVVs are partial",
                m->duration_s, p->opt.tau_s);
  double rate = fr__slowest_decay(p->w);
  if (rate > 0 && p->lead_in == 0 && m->duration_s < 10.0 / rate)
    add_warning(m, FR_COMFORT_WARN_TRANSIENT,
                "record of %g s is short against the %g s settling of the %s filters: the "
                "start-up transient is kept and may bias a_w (discard a lead-in)",
                m->duration_s, 10.0 / rate, wn);
  if (m->crest_factor > FR_COMFORT_CREST_LIMIT)
    add_warning(m, FR_COMFORT_WARN_CREST,
                "crest factor %.3g exceeds 9: the basic r.m.s. method may underestimate the "
                "effect; judge by MTVV and VDV (ISO 2631-1 6.2)",
                m->crest_factor);
  if (m->mtvv_ratio_exceeded)
    add_warning(m, FR_COMFORT_WARN_MTVV_RATIO,
                "MTVV/a_w = %.3g exceeds 1.5: report the MTVV beside a_w (ISO 2631-1 6.3.3)",
                m->mtvv_ratio);
  if (m->vdv_ratio_exceeded)
    add_warning(m, FR_COMFORT_WARN_VDV_RATIO,
                "VDV/(a_w T^1/4) = %.3g exceeds 1.75: report the VDV beside a_w (ISO 2631-1 6.3.3)",
                m->vdv_ratio);
}

int fr_comfort_stream_metrics(const fr_comfort_workspace *ws, fr_comfort_metrics *out,
                              fr_error *err) {
  if (ws->acc.n < 2)
    return fr_error_set(err, FR_EINPUT,
                        "need at least two samples after the lead-in (have %zu, lead-in %zu)",
                        ws->acc.n, ws->plan->lead_in);
  fill_metrics(ws->plan, &ws->acc, out);
  return FR_OK;
}

/* Weight with the FFT: the result lands in ws->buf[0..n). */
static void fft_weight(fr_comfort_workspace *ws, const double *a, size_t n) {
  memcpy(ws->buf, a, n * sizeof(double));
  memset(ws->buf + n, 0, (ws->nfft - n) * sizeof(double));
  fftw_execute((fftw_plan)ws->fwd);
  fftw_complex *s = (fftw_complex *)ws->spec;
  const fftw_complex *h = (const fftw_complex *)ws->hbin;
  size_t nc = ws->nfft / 2 + 1;
  for (size_t k = 0; k < nc; k++) {
    double re = s[k][0] * h[k][0] - s[k][1] * h[k][1];
    double im = s[k][0] * h[k][1] + s[k][1] * h[k][0];
    s[k][0] = re;
    s[k][1] = im;
  }
  fftw_execute((fftw_plan)ws->inv);
}

static int check_call(const fr_comfort_plan *p, fr_comfort_workspace *ws, const double *a,
                      size_t n, fr_error *err) {
  if (!p || !ws || (!a && n))
    return fr_error_set(err, FR_EINVAL, "comfort evaluate: NULL argument");
  if (p->opt.method == FR_COMFORT_FFT && (n > ws->max_n || ws->plan != p))
    return fr_error_set(err, FR_EINVAL, "signal of %zu samples does not fit this FFT workspace", n);
  if (n < p->lead_in + 2)
    return fr_error_set(err, FR_EINPUT,
                        "need at least two samples after the lead-in (have %zu, lead-in %zu)", n,
                        p->lead_in);
  return check_finite(a, n, 0, err);
}

int fr_comfort_evaluate(const fr_comfort_plan *p, fr_comfort_workspace *ws, const double *a,
                        size_t n, fr_comfort_metrics *out, fr_error *err) {
  int rc = check_call(p, ws, a, n, err);
  if (!rc) rc = fr_comfort_stream_reset(p, ws, err);
  if (rc) return rc;
  if (p->opt.method == FR_COMFORT_IIR) {
    rc = fr_comfort_stream_push(ws, a, n, err);
    if (rc) return rc;
  } else {
    fft_weight(ws, a, n);
    fr__acc acc = ws->acc;
    for (size_t i = p->lead_in; i < n; i++) acc_step(&acc, ws->ring, p->window, p->alpha, a[i], ws->buf[i]);
    acc.pushed = n;
    ws->acc = acc;
  }
  return fr_comfort_stream_metrics(ws, out, err);
}

int fr_comfort_weight(const fr_comfort_plan *p, fr_comfort_workspace *ws, const double *a,
                      size_t n, double *aw, fr_error *err) {
  if (!p || !ws || (!a && n) || (!aw && n))
    return fr_error_set(err, FR_EINVAL, "comfort weight: NULL argument");
  if (p->opt.method == FR_COMFORT_FFT && (n > ws->max_n || ws->plan != p))
    return fr_error_set(err, FR_EINVAL, "signal of %zu samples does not fit this FFT workspace", n);
  int rc = check_finite(a, n, 0, err);
  if (rc) return rc;
  if (p->opt.method == FR_COMFORT_IIR) {
    double z[FR__MAX_SECTIONS][2];
    memset(z, 0, sizeof z);
    for (size_t i = 0; i < n; i++) aw[i] = cascade_step(p->bq, p->nsec, z, a[i]);
  } else {
    fft_weight(ws, a, n);
    memmove(aw, ws->buf, n * sizeof(double));
  }
  return FR_OK;
}

int fr_comfort_running_rms(const fr_comfort_plan *p, fr_comfort_workspace *ws, const double *a,
                           size_t n, double *lin, double *expo, fr_error *err) {
  double *y = lin ? lin : expo;
  if (!y) return FR_OK;
  int rc = fr_comfort_stream_reset(p, ws, err);
  if (!rc) rc = fr_comfort_weight(p, ws, a, n, y, err);
  if (rc) return rc;
  const size_t L = p->window;
  double sum = 0, m = 0;
  size_t pos = 0;
  for (size_t i = 0; i < n; i++) {
    double y2 = y[i] * y[i];
    m += p->alpha * (y2 - m);
    sum += y2 - ws->ring[pos];
    ws->ring[pos] = y2;
    if (++pos == L) {
      double s = 0;
      for (size_t k = 0; k < L; k++) s += ws->ring[k];
      sum = s;
      pos = 0;
    }
    if (expo) expo[i] = sqrt(m);
    if (lin) lin[i] = sqrt(sum > 0 ? sum / (double)L : 0.0);
  }
  memset(ws->ring, 0, p->window * sizeof *ws->ring);
  return FR_OK;
}

int fr_comfort_evaluate_signal(fr_weighting w, double fs, const fr_comfort_options *opt,
                               const double *a, size_t n, fr_comfort_metrics *out, fr_error *err) {
  fr_comfort_plan *p = NULL;
  fr_comfort_workspace *ws = NULL;
  int rc = fr_comfort_plan_new(w, fs, opt, &p, err);
  if (!rc) rc = fr_comfort_workspace_new(p, n, &ws, err);
  if (!rc) rc = fr_comfort_evaluate(p, ws, a, n, out, err);
  fr_comfort_workspace_free(ws);
  fr_comfort_plan_free(p);
  return rc;
}
