/* road: every allocation failure is reported as FR_ENOMEM (never a crash, a
 * half-built object or a leaked block): each call is repeated with the n-th
 * allocation failing, n = 1, 2, ... until it succeeds (tests/alloc_fail.h). */
#include <stdlib.h>

#include "alloc_fail.h"
#include "flexride/road.h"
#include "harness.h"

typedef int (*op_fn)(void);

static int op_parse_measured(void) {
  fr_road *r = NULL;
  int rc = fr_road_parse("file:tests/road/data/good_lr.csv", &r, NULL);
  fr_road_free(r);
  return rc;
}

static int op_parse_table(void) {
  fr_road *r = NULL;
  int rc = fr_road_parse("file:tests/road/data/psd_table.csv", &r, NULL);
  fr_road_free(r);
  return rc;
}

static int op_synth(void) {
  fr_road *r = NULL;
  fr_road_synth *p = NULL;
  fr_road_synth_work *w = NULL;
  fr_road_synth_options o;
  fr_road_synth_options_default(&o);
  o.length_m = 20;
  o.tracks = FR_ROAD_TRACKS_COHERENT;
  o.method = FR_ROAD_METHOD_HARMONIC;
  double z[401], s[401];
  int rc = fr_road_parse("iso:B", &r, NULL);
  if (!rc) rc = fr_road_synth_new(r, &o, &p, NULL);
  if (!rc) rc = fr_road_synth_work_new(p, &w, NULL);
  if (!rc) rc = fr_road_synth_execute(p, w, 1, z, NULL, s, NULL, NULL);
  fr_road_synth_work_free(w);
  fr_road_synth_free(p);
  fr_road_free(r);
  return rc;
}

static int op_analyze(void) {
  static double z[6001];
  for (int i = 0; i < 6001; i++) z[i] = 1e-3 * ((i * 7919) % 101 - 50) / 50.0;
  fr_road_analysis *a = NULL;
  int rc = fr_road_analyze(z, 6001, 0.05, NULL, &a, NULL);
  fr_road_analysis_free(a);
  return rc;
}

FR_TEST(every_allocation_failure_is_enomem) {
  op_fn ops[] = {op_parse_measured, op_parse_table, op_synth, op_analyze};
  const char *names[] = {"parse measured", "parse table", "synthesis", "analysis"};
  for (int k = 0; k < 4; k++) {
    int ok = 0;
    for (long n = 1; n < 500 && !ok; n++) {
      fr_test_alloc_hook(n);
      int rc = ops[k]();
      fr_test_alloc_unhook();
      FR_CHECK_MSG(fr_test_alloc.live == 0, "%s with allocation %ld failing: %ld blocks leaked",
                   names[k], n, fr_test_alloc.live);
      if (rc == 0)
        ok = 1;
      else
        FR_CHECK_MSG(rc == FR_ENOMEM, "%s with allocation %ld failing: code %d", names[k], n, rc);
    }
    FR_CHECK_MSG(ok, "%s never succeeded", names[k]);
  }
}

FR_TEST_MAIN(every_allocation_failure_is_enomem)
