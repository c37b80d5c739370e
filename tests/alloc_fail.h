/* flexride tests — the allocation-failure hook shared by the test programs.
 *
 *   fr_test_alloc_hook(k);   ... library calls ...   fr_test_alloc_unhook();
 *
 * fails the k-th allocation (1-based; k <= 0: none fail, count only) made
 * through the library's allocator (fr_set_allocator), counts every allocation
 * (fr_test_alloc.calls) and the blocks still live (fr_test_alloc.live), so a
 * test can check that an error path returned FR_ENOMEM and leaked nothing.
 * The counters are updated atomically, so the library may allocate from
 * several threads (a study running cases in parallel); which allocation is
 * the k-th then depends on the threads' timing. */
#ifndef FR_TEST_ALLOC_FAIL_H
#define FR_TEST_ALLOC_FAIL_H

#include <stdlib.h>

#include "flexride/error.h"

static struct {
  long calls;   /* allocations attempted since the hook */
  long fail_at; /* which one fails (1-based), <= 0 for none */
  long live;    /* blocks handed out and not freed since the hook */
} fr_test_alloc;

static void *fr__ta_malloc(size_t n, void *user) {
  (void)user;
  if (__atomic_add_fetch(&fr_test_alloc.calls, 1, __ATOMIC_RELAXED) == fr_test_alloc.fail_at)
    return NULL;
  void *p = malloc(n);
  if (p) __atomic_add_fetch(&fr_test_alloc.live, 1, __ATOMIC_RELAXED);
  return p;
}

static void *fr__ta_realloc(void *p, size_t n, void *user) {
  (void)user;
  if (__atomic_add_fetch(&fr_test_alloc.calls, 1, __ATOMIC_RELAXED) == fr_test_alloc.fail_at)
    return NULL;
  void *q = realloc(p, n);
  if (q && !p) __atomic_add_fetch(&fr_test_alloc.live, 1, __ATOMIC_RELAXED);
  return q;
}

static void fr__ta_free(void *p, void *user) {
  (void)user;
  if (p) __atomic_sub_fetch(&fr_test_alloc.live, 1, __ATOMIC_RELAXED);
  free(p);
}

static inline void fr_test_alloc_hook(long fail_at) {
  fr_test_alloc.calls = 0;
  fr_test_alloc.fail_at = fail_at;
  fr_test_alloc.live = 0;
  fr_allocator a = {fr__ta_malloc, fr__ta_realloc, fr__ta_free, NULL};
  fr_set_allocator(&a);
}

static inline void fr_test_alloc_unhook(void) { fr_set_allocator(NULL); }

#endif
