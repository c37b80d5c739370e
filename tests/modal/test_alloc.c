/* Allocation failures: fail the k-th library allocation for k = 1, 2, ... until
 * the call succeeds; every failure must be FR_ENOMEM with no crash and nothing
 * leaked (the sanitizer run checks leaks), and the final success must give the
 * same answer as an unhooked run. Covers the Cholesky factor and solve, both
 * eigen-solvers, energy shares, descriptions and the VTK writer. */
#include <unistd.h>

#include "flexride/linalg.h"
#include "flexride/modal.h"
#include "flexride/vtk.h"
#include "alloc_fail.h"
#include "harness.h"


static fr_linsys *chain(int n, fr_error *err) {
  fr_linsys *s = NULL;
  if (fr_linsys_new(n, &s, err)) return NULL;
  int g1, g2;
  fr_linsys_group(s, "frame bending", &g1, err);
  fr_linsys_group(s, "seat", &g2, err);
  double t[2] = {1, -1};
  for (int i = 0; i < n - 1; i++) {
    char name[16];
    snprintf(name, sizeof name, "n%d", i);
    fr_linsys_set_dof(s, i, FR_DOF_UY, name, err);
    fr_linsys_add_node(s, name, (double)i, (i % 2) ? 0.4 : -0.4, i, -1, -1, err);
    fr_linsys_add(s, FR_MAT_M, g1, i, i, 2.0 + 0.01 * i, err);
    fr_linsys_add(s, FR_MAT_K, g1, i, i, 100.0, err);
    if (i + 2 < n) {
      int d[2] = {i, i + 1};
      fr_linsys_add_outer(s, FR_MAT_K, g1, 2, d, t, 1e4, err);
    }
  }
  for (int i = 0; i + 2 < n; i++) fr_linsys_add_line(s, i, i + 1, err);
  int d[2] = {n - 1, 0};
  fr_linsys_add(s, FR_MAT_M, g2, n - 1, n - 1, 1.0, err);
  fr_linsys_add_outer(s, FR_MAT_K, g2, 2, d, t, 50.0, err);
  if (fr_linsys_finalize(s, err)) {
    fr_linsys_free(s);
    return NULL;
  }
  return s;
}

/* One complete job; returns its status and the first eigenvalue + a checksum. */
static int job(const fr_linsys *s, fr_eig_method method, const char *vtk, double *out) {
  fr_error err = {0};
  fr_modes *md = NULL;
  fr_chol *f = NULL;
  fr_chol_workspace *w = NULL;
  fr_csc K;
  fr_linsys_matrix(s, FR_MAT_K, -1, &K);
  double one = 1.0, b[40] = {0};
  b[3] = 1.0;
  fr_modal_options opt = {6, method, 0};
  int rc = fr_chol_factor(1, &K, &one, &f, &err);
  if (!rc) rc = fr_chol_workspace_new(f, &w, &err);
  if (!rc) rc = fr_chol_solve(f, w, b, &err);
  if (!rc) rc = fr_modal_solve(s, &opt, &md, &err);
  double sh[2] = {0, 0};
  char desc[128] = "";
  if (!rc) rc = fr_modes_energy(md, s, 1, NULL, NULL, sh, NULL, &err);
  if (!rc) rc = fr_modes_describe(md, s, 1, desc, sizeof desc, &err);
  if (!rc) rc = fr_vtk_write_modes(vtk, s, md, &err);
  if (!rc) {
    out[0] = fr_modes_eigenvalue(md, 0);
    out[1] = b[3] + sh[0] + (double)strlen(desc);
  }
  if (rc) FR_CHECK_MSG(rc == FR_ENOMEM, "rc %d (%s) on allocation failure", rc, err.message);
  fr_modes_free(md);
  fr_chol_workspace_free(w);
  fr_chol_free(f);
  return rc;
}

static void run(fr_eig_method method) {
  fr_error err = {0};
  fr_linsys *s = chain(40, &err);
  FR_CHECK(s != NULL);
  if (!s) return;
  char vtk[256];
  snprintf(vtk, sizeof vtk, "%s/test_alloc_%d.vtk", FR_BINARY_DIR, (int)getpid());
  double ref[2], got[2];
  FR_CHECK_INT(job(s, method, vtk, ref), 0);
  int failures = 0;
  for (long k = 1; k < 100000; k++) {
    fr_test_alloc_hook(k);
    int rc = job(s, method, vtk, got);
    fr_test_alloc_unhook();
    FR_CHECK_MSG(fr_test_alloc.live == 0, "k = %ld: %ld blocks leaked (rc %d)", k,
                 fr_test_alloc.live, rc);
    if (rc == 0) {
      FR_CHECK(got[0] == ref[0] && got[1] == ref[1]);
      break;
    }
    failures++;
  }
  FR_CHECK(failures > 5); /* the hook did reach the library's allocations */
  remove(vtk);
  fr_linsys_free(s);
}

FR_TEST(alloc_failures_dense) { run(FR_EIG_DENSE); }
FR_TEST(alloc_failures_lanczos) { run(FR_EIG_LANCZOS); }

FR_TEST_MAIN(alloc_failures_dense, alloc_failures_lanczos)
