/* flexride benchmark — studies: the example sweep (108 cases of the bus,
 * modal method, adaptive counts) end to end on the machine's threads; its
 * speed-up from 2 threads over 1 (cases in parallel within one process) and
 * from 2 MPI ranks over 1 (one thread per rank); and the peak memory of one
 * case with 256 and with 1024 profiles (flat: the runner keeps accumulators,
 * not profiles). Run from the source directory (scripts/bench.sh). */
#include <libgen.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <unistd.h>

#include "bench.h"
#include "flexride/study.h"

static char prog[2048];

static double children_cpu_s(void) {
  struct rusage ru;
  getrusage(RUSAGE_CHILDREN, &ru);
  return (double)ru.ru_utime.tv_sec + 1e-6 * (double)ru.ru_utime.tv_usec +
         (double)ru.ru_stime.tv_sec + 1e-6 * (double)ru.ru_stime.tv_usec;
}

/* Wall time of the command; *cpu gets the CPU seconds of its processes (on a
 * machine shared with other work, wall times overstate; CPU does not), and
 * *busiest the CPU seconds of its busiest rank as `flexride study` reports. */
static double run_cli(const char *launcher, const char *study, const char *options,
                      const char *db, double *cpu, double *busiest) {
  char cmd[8192];
  snprintf(cmd, sizeof cmd, "rm -f '%s' '%s-wal' '%s-shm' && %s '%s' study '%s' %s --db '%s'", db,
           db, db, launcher, prog, study, options, db);
  double c0 = children_cpu_s();
  double t0 = fr_bench_now();
  FILE *p = popen(cmd, "r");
  char line[4096] = "";
  *busiest = 0;
  while (p && fgets(line, sizeof line, p)) {
    const char *b = strstr(line, "busiest rank ");
    if (b) *busiest = strtod(b + 13, NULL);
  }
  int rc = p ? pclose(p) : -1;
  double t = fr_bench_now() - t0;
  *cpu = children_cpu_s() - c0;
  if (rc != 0) fprintf(stderr, "bench_study: '%s' failed (%d)\n", cmd, rc);
  return rc == 0 ? t : 1e30;
}

static void write_file(const char *path, const char *text) {
  FILE *f = fopen(path, "w");
  if (f) {
    fputs(text, f);
    fclose(f);
  }
}

static long maxrss_kb(void) {
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_maxrss;
}

static int run_lib(const char *dir, const char *name, int profiles, double *seconds) {
  char text[2048], path[1024], db[1024];
  snprintf(text, sizeof text,
           "flexride_study: 1\nmodel: %s/examples/urban-bus.yaml\nload_cases: [gvw]\n"
           "speeds_kmh: [80]\nroads: [good]\nmethod: modal\nprofiles: %d\nseed: 5\n",
           FR_SOURCE_DIR, profiles);
  snprintf(path, sizeof path, "%s/%s.yaml", dir, name);
  snprintf(db, sizeof db, "%s/%s.db", dir, name);
  write_file(path, text);
  remove(db);
  fr_error err = {0};
  fr_study *st = NULL;
  if (fr_study_load(path, &st, &err)) {
    fprintf(stderr, "%s\n", err.message);
    return 1;
  }
  fr_study_run_options o;
  fr_study_run_options_init(&o);
  o.db_path = db;
  fr_study_run_result res;
  double t0 = fr_bench_now();
  int rc = fr_study_run(st, &o, &res, &err);
  *seconds = fr_bench_now() - t0;
  if (rc) fprintf(stderr, "%s\n", err.message);
  fr_study_free(st);
  return rc;
}

int main(int argc, char **argv) {
  (void)argc;
  char self[2048];
  snprintf(self, sizeof self, "%s", argv[0]);
  snprintf(prog, sizeof prog, "%s/../flexride", dirname(self));
  const char *dir = "/tmp/flexride-bench-study";
  char cmd[256];
  snprintf(cmd, sizeof cmd, "mkdir -p %s", dir);
  if (system(cmd) != 0) return 1;
  setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);

  /* 1. The example sweep, one process, OpenMP default. */
  char db[1024];
  snprintf(db, sizeof db, "%s/sweep.db", dir);
  double cpu = 0, cpu1 = 0, cpu2 = 0, b0 = 0, b1 = 0, b2 = 0;
  double t = run_cli("", "examples/study-speed-sweep.yaml", "", db, &cpu, &b0);
  printf("example sweep: %.2f s wall, %.2f s CPU\n", t, cpu);
  fr_bench_report("study_example_sweep_108_cases", t, "s", 60.0, 1);

  /* 2. OpenMP: the same sweep on one thread and on two (cases in parallel). */
  double tt1 = run_cli("", "examples/study-speed-sweep.yaml", "--threads 1", db, &cpu1, &b1);
  double tt2 = run_cli("", "examples/study-speed-sweep.yaml", "--threads 2", db, &cpu2, &b2);
  printf("--threads 1: %.2f s wall (%.2f s CPU), --threads 2: %.2f s wall (%.2f s CPU)\n", tt1,
         cpu1, tt2, cpu2);
  fr_bench_report("study_openmp_2_threads_speedup_wall", tt1 / tt2, "x", 1.8, 0);

  /* 3. MPI: the same sweep, one thread per rank. The wall time includes
   * mpirun's start-up (~0.4 s, the same for 1 and 2 ranks). */
  snprintf(db, sizeof db, "%s/mpi1.db", dir);
  double t1 = run_cli("OMP_NUM_THREADS=1 mpirun -n 1 --oversubscribe",
                      "examples/study-speed-sweep.yaml", "", db, &cpu1, &b1);
  snprintf(db, sizeof db, "%s/mpi2.db", dir);
  double t2 = run_cli("OMP_NUM_THREADS=1 mpirun -n 2 --oversubscribe",
                      "examples/study-speed-sweep.yaml", "", db, &cpu2, &b2);
  printf("mpirun -n 1: %.2f s wall (%.2f s CPU), -n 2: %.2f s wall (%.2f s CPU, busiest rank "
         "%.2f s)\n", t1, cpu1, t2, cpu2, b2);
  fr_bench_report("study_mpi_2_ranks_speedup_wall", t1 / t2, "x", 1.8, 0);
  /* What the wall clock would show on an idle machine: one rank's CPU over
   * the busiest of two ranks (work split and MPI overhead, not the load). */
  fr_bench_report("study_mpi_2_ranks_speedup_cpu_bound", b2 > 0 ? b1 / b2 : 0, "x", 1.8, 0);

  /* 4. Memory: peak RSS grows by (almost) nothing from 256 to 1024 profiles
   * (after a 16-profile run has made the one-time allocations: threads,
   * caches, the first plan). */
  double s16 = 0, s256 = 0, s1024 = 0;
  if (run_lib(dir, "mem16", 16, &s16)) return 1;
  if (run_lib(dir, "mem256", 256, &s256)) return 1;
  long r256 = maxrss_kb();
  if (run_lib(dir, "mem1024", 1024, &s1024)) return 1;
  long r1024 = maxrss_kb();
  printf("peak RSS after 256 profiles %ld kB (%.2f s), after 1024 profiles %ld kB (%.2f s)\n",
         r256, s256, r1024, s1024);
  fr_bench_report("study_peak_rss_growth_256_to_1024_profiles",
                  (double)(r1024 - r256) / 1024.0, "MB", 2.0, 1);
  return 0;
}
