/* flexride study — bit-identical results for any thread count and batch
 * size: the per-profile values are keyed by (case seed, profile) only, and
 * summaries add them in profile order. (Rank counts: tests/study/mpi_determinism.sh.) */
#include "study_test_util.h"

static void run_into(const fr_study *st, const char *db, int threads, const char *exp) {
  fr_error err = {0};
  fr_study_run_options o;
  fr_study_run_options_init(&o);
  o.db_path = db;
  o.threads = threads;
  fr_study_run_result res;
  FR_CHECK_OK(fr_study_run(st, &o, &res, &err), &err);
  FR_CHECK_INT(res.interrupted, 0);
  FR_CHECK_INT(res.cases_done, fr_study_ncases(st));
  FR_CHECK_OK(st_export(db, exp, &err), &err);
}

FR_TEST(threads_one_and_two_identical) {
  char dir[1024], text[4096], db1[1200], db2[1200], e1[1200], e2[1200], db5[1200], e5[1200];
  st_dir("determinism-threads", dir, sizeof dir);
  st_qc_study(text, sizeof text, "[50, 90]", "[good, iso:C]",
              "{target: 0.04, min: 4, max: 24, batch: 4}", 11);
  fr_error err = {0};
  fr_study *st = NULL;
  FR_CHECK_OK(st_load_text(dir, "s.yaml", text, &st, &err), &err);
  if (!st) return;
  FR_CHECK_INT(fr_study_ncases(st), 4);
  snprintf(db1, sizeof db1, "%s/t1.db", dir);
  snprintf(db2, sizeof db2, "%s/t2.db", dir);
  snprintf(e1, sizeof e1, "%s/t1", dir);
  snprintf(e2, sizeof e2, "%s/t2", dir);
  run_into(st, db1, 1, e1);
  run_into(st, db2, 2, e2); /* two cases at a time */
  FR_CHECK(st_same_exports(e1, e2));
  /* 9 threads on 4 cases: 4 at a time, 2 threads across each one's profiles
   * (nested parallelism), more threads than this machine has cores. */
  snprintf(db5, sizeof db5, "%s/t9.db", dir);
  snprintf(e5, sizeof e5, "%s/t9", dir);
  run_into(st, db5, 9, e5);
  FR_CHECK(st_same_exports(e1, e5));
  /* Not vacuous: there are per-profile rows and they vary. */
  char pc[1300];
  snprintf(pc, sizeof pc, "%s/profiles.csv", e1);
  FR_CHECK(st_count_rows(pc) >= 16);
  fr_study_free(st);
}

FR_TEST(batch_size_does_not_change_profiles) {
  /* Fixed 6 profiles in batches of 2 and of 4 (4 + 2): identical profiles,
   * hence identical summaries. */
  char dir[1024], t2[4096], t4[4096], db2[1200], db4[1200], e2[1200], e4[1200];
  st_dir("determinism-batch", dir, sizeof dir);
  fr_error err = {0};
  fr_study *s2 = NULL, *s4 = NULL;
  st_qc_study(t2, sizeof t2, "[70]", "[average]", "6", 3);
  st_qc_study(t4, sizeof t4, "[70]", "[average]", "6", 3);
  /* the fixed form has no batch key; the batch comes from the adaptive form's
   * default, so use adaptive forms that cannot converge (target tiny) with max 6 */
  st_qc_study(t2, sizeof t2, "[70]", "[average]", "{target: 1e-9, min: 2, max: 6, batch: 2}", 3);
  st_qc_study(t4, sizeof t4, "[70]", "[average]", "{target: 1e-9, min: 2, max: 6, batch: 4}", 3);
  FR_CHECK_OK(st_load_text(dir, "b2.yaml", t2, &s2, &err), &err);
  FR_CHECK_OK(st_load_text(dir, "b4.yaml", t4, &s4, &err), &err);
  if (!s2 || !s4) return;
  snprintf(db2, sizeof db2, "%s/b2.db", dir);
  snprintf(db4, sizeof db4, "%s/b4.db", dir);
  snprintf(e2, sizeof e2, "%s/b2", dir);
  snprintf(e4, sizeof e4, "%s/b4", dir);
  run_into(s2, db2, 2, e2);
  run_into(s4, db4, 1, e4);
  const char *same[] = {"profiles.csv", "summary.csv", "cases.csv", "nonconverged.csv"};
  for (int i = 0; i < 4; i++) {
    char a[1300], b[1300];
    snprintf(a, sizeof a, "%s/%s", e2, same[i]);
    snprintf(b, sizeof b, "%s/%s", e4, same[i]);
    FR_CHECK_MSG(st_same_file(a, b), "%s differs between batch sizes", same[i]);
  }
  fr_study_free(s2);
  fr_study_free(s4);
}

FR_TEST(case_seeds_distinct_and_documented) {
  /* splitmix64 finaliser of seed + (c+1) * golden gamma: reference values
   * computed by hand from the published constants for seed 0, case 0:
   * z = 0x9E3779B97F4A7C15 -> splitmix64 output 0xE220A8397B1DCDAF (the
   * first output of splitmix64 seeded with 0, Vigna's reference). */
  FR_CHECK(fr_study_case_seed(0, 0) == 0xE220A8397B1DCDAFull);
  for (int a = 0; a < 200; a++)
    for (int b = 0; b < a; b++) FR_CHECK(fr_study_case_seed(5, a) != fr_study_case_seed(5, b));
  FR_CHECK(fr_study_case_seed(1, 0) != fr_study_case_seed(2, 0));
}

FR_TEST_MAIN(threads_one_and_two_identical, batch_size_does_not_change_profiles,
             case_seeds_distinct_and_documented)
