/* fr_modal_solve_to: every mode up to a frequency and the first one above it,
 * the same modes as the full dense solve (the bus, 516 DOFs: Lanczos); small
 * systems: all modes (dense). */
#include <math.h>
#include <string.h>

#include "flexride/fem.h"
#include "flexride/modal.h"
#include "flexride/model.h"
#include "harness.h"
#include "load_system.h"

static int count_below(const fr_modes *m, double f) {
  int k = 0;
  while (k < fr_modes_count(m) && fr_modes_frequency_hz(m, k) <= f) k++;
  return k;
}

FR_TEST(bus_modes_to_frequency_match_dense) {
  fr_linsys *s = fr_test_load_system("examples/urban-bus.yaml", 1);
  if (!s) return;
  fr_error e = {0};
  fr_modes *all = NULL;
  fr_modal_options mo;
  memset(&mo, 0, sizeof mo);
  mo.method = FR_EIG_DENSE;
  FR_CHECK_OK(fr_modal_solve(s, &mo, &all, &e), &e);
  /* 40 Hz lies within the first 64 modes, 250 Hz beyond them (a second solve, 128). */
  const double fs[] = {40.0, 250.0};
  for (int t = 0; t < 2 && all; t++) {
    fr_modes *m = NULL;
    FR_CHECK_OK(fr_modal_solve_to(s, fs[t], &m, &e), &e);
    if (!m) continue;
    int nb = count_below(all, fs[t]), got = fr_modes_count(m);
    printf("  %g Hz: %d modes solved (%s), %d of them up to it (dense: %d)\n", fs[t], got,
           fr_modes_method(m) == FR_EIG_LANCZOS ? "Lanczos" : "dense", count_below(m, fs[t]),
           nb);
    FR_CHECK_INT(fr_modes_method(m), FR_EIG_LANCZOS);
    FR_CHECK_INT(count_below(m, fs[t]), nb); /* none missing below the frequency */
    FR_CHECK(got > nb && fr_modes_frequency_hz(m, got - 1) > fs[t]); /* one beyond it */
    /* Lanczos against dense: ARPACK's convergence tolerance, not round-off */
    for (int k = 0; k <= nb && k < got; k++)
      FR_CHECK_REL(fr_modes_frequency_hz(m, k), fr_modes_frequency_hz(all, k), 1e-7);
    fr_modes_free(m);
  }
  fr_modes_free(all);
  fr_linsys_free(s);
}

FR_TEST(small_system_all_modes_and_bad_arguments) {
  fr_linsys *s = fr_test_load_system("examples/quarter-car.yaml", -1);
  if (!s) return;
  fr_error e = {0};
  fr_modes *m = NULL;
  FR_CHECK_OK(fr_modal_solve_to(s, 0.5, &m, &e), &e); /* below both modes: still all */
  FR_CHECK_INT(fr_modes_count(m), 2);
  FR_CHECK_INT(fr_modes_method(m), FR_EIG_DENSE);
  fr_modes_free(m);
  m = (fr_modes *)s;
  FR_CHECK(fr_modal_solve_to(s, NAN, &m, &e) == FR_EINVAL && !m);
  FR_CHECK(strstr(e.message, "not finite") != NULL);
  FR_CHECK(fr_modal_solve_to(NULL, 10.0, &m, &e) == FR_EINVAL && !m);
  FR_CHECK(fr_modal_solve_to(s, 10.0, NULL, &e) == FR_EINVAL);
  fr_linsys_free(s);
}

FR_TEST_MAIN(bus_modes_to_frequency_match_dense, small_system_all_modes_and_bad_arguments)
