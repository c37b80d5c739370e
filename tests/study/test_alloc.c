/* flexride study — out of memory anywhere in a study run on two threads (cases
 * in parallel): the run returns FR_ENOMEM with a message (or, where the
 * library can do without the block, succeeds with the same results), leaks
 * nothing, leaves a store that --resume finishes to exactly the exports of an
 * uninterrupted run, and counts no profile it did not compute. */
#include <string.h>

#include "alloc_fail.h"
#include "study_test_util.h"

static int run(const fr_study *st, const char *db, int resume, fr_study_run_result *res,
               fr_error *err) {
  fr_study_run_options o;
  fr_study_run_options_init(&o);
  o.db_path = db;
  o.resume = resume;
  o.threads = 2;
  return fr_study_run(st, &o, res, err);
}

FR_TEST(allocation_failures_two_threads) {
  char dir[1024], text[4096], db[1200], ref[1200], exp[1200];
  st_dir("alloc", dir, sizeof dir);
  st_qc_study(text, sizeof text, "[50, 90]", "[good, iso:C]",
              "{target: 0.001, min: 4, max: 8, batch: 4}", 21);
  fr_error err = {0};
  fr_study *st = NULL;
  FR_CHECK_OK(st_load_text(dir, "s.yaml", text, &st, &err), &err);
  if (!st) return;
  /* The reference, counting the allocations of one run. */
  snprintf(db, sizeof db, "%s/ref.db", dir);
  snprintf(ref, sizeof ref, "%s/ref", dir);
  remove(db);
  fr_study_run_result res;
  fr_test_alloc_hook(0);
  FR_CHECK_OK(run(st, db, 0, &res, &err), &err);
  fr_test_alloc_unhook();
  long total = fr_test_alloc.calls;
  FR_CHECK_INT(fr_test_alloc.live, 0);
  FR_CHECK_OK(st_export(db, ref, &err), &err);
  printf("  %ld allocations in one run of %lld profiles\n", total, res.profiles_stored);
  FR_CHECK(total > 100);
  int failed = 0, resumed = 0;
  long step = total / 60 > 0 ? total / 60 : 1; /* ~60 failure points spread over the run */
  for (long k = 1; k <= total; k += step) {
    snprintf(db, sizeof db, "%s/k.db", dir);
    remove(db);
    fr_error e = {0};
    memset(&res, 0, sizeof res);
    fr_test_alloc_hook(k);
    int rc = run(st, db, 0, &res, &e);
    fr_test_alloc_unhook();
    FR_CHECK_MSG(fr_test_alloc.live == 0, "allocation %ld failing: %ld blocks leaked", k,
                 fr_test_alloc.live);
    FR_CHECK_MSG(rc == 0 || rc == FR_ENOMEM, "allocation %ld failing: code %d (%s)", k, rc,
                 e.message);
    if (rc == FR_ENOMEM) {
      failed++;
      FR_CHECK_MSG(strstr(e.message, "out of memory") != NULL, "allocation %ld: '%s'", k,
                   e.message);
      FR_CHECK(res.profiles_computed >= res.profiles_stored);
      FR_CHECK(res.profiles_computed <= res.profiles_stored + 2 * 4); /* two batches in flight */
      FILE *f = fopen(db, "rb");
      if (!f) continue; /* failed before the store was made */
      fclose(f);
      /* The store is whole: resuming without the failure finishes the study. */
      fr_error e2 = {0};
      FR_CHECK_OK(run(st, db, 1, &res, &e2), &e2);
      resumed++;
    }
    snprintf(exp, sizeof exp, "%s/k%ld", dir, k);
    FR_CHECK_OK(st_export(db, exp, &err), &err);
    FR_CHECK_MSG(st_same_exports(ref, exp), "allocation %ld failing: exports differ", k);
  }
  printf("  %d failure points failed the run (%d of them resumed), the rest did not need the "
         "block\n", failed, resumed);
  FR_CHECK(failed > 10 && resumed > 5);
  fr_study_free(st);
}

FR_TEST_MAIN(allocation_failures_two_threads)
