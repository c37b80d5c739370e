/* flexride tests — a model file's linear system for one load case (-1: none),
 * or NULL with a failed check: fr_test_load_system("examples/urban-bus.yaml", 1). */
#ifndef FR_TEST_LOAD_SYSTEM_H
#define FR_TEST_LOAD_SYSTEM_H

#include "flexride/fem.h"
#include "flexride/model.h"
#include "harness.h"

static inline fr_linsys *fr_test_load_system(const char *path, int load_case) {
  fr_error e = {0};
  fr_model *m = NULL;
  FR_CHECK_OK(fr_model_load(path, &m, &e), &e);
  fr_linsys *s = NULL;
  if (m) FR_CHECK_OK(fr_fem_build(m, load_case, NULL, &s, &e), &e);
  fr_model_free(m);
  return s;
}

#endif
