/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Issue 12, defect 1: a mapping of 100 000 keys (1.3 MB) reads, every key kept in order, and a
 * duplicate of an early key at the end is still found, at its line and column, naming the first's
 * line; the same below the size where the check scans instead of hashing. The time of the read is
 * printed (it took about 50 s when every key was compared with every earlier one). */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "check.h"
#include "hqkit/io.h"

/* A mapping of n keys "key_0: 0" ..., then, with dup >= 0, key_dup again. */
static void write_map(const char *path, int n, int dup)
{
  FILE *f = fopen(path, "w");
  CHECK(f != NULL);
  if (!f) return;
  for (int i = 0; i < n; i++) fprintf(f, "key_%d: %d\n", i, i);
  if (dup >= 0) fprintf(f, "key_%d: again\n", dup);
  CHECK(fclose(f) == 0);
}

int main(int argc, char **argv)
{
  if (argc < 2) CHECK_DONE();
  char path[1024];
  snprintf(path, sizeof path, "%s/yaml_keys.yaml", argv[1]);
  const int n = 100000;
  write_map(path, n, -1);
  hq_diag d;
  struct timespec t0, t1;
  clock_gettime(CLOCK_MONOTONIC, &t0);
  hq_ydoc *doc = hq_ydoc_read(path, &d);
  clock_gettime(CLOCK_MONOTONIC, &t1);
  CHECK(doc && doc->root && doc->root->n == n);
  if (doc && doc->root && doc->root->n == n) {
    CHECK_STR(doc->root->keys[0]->text, "key_0");
    CHECK_STR(doc->root->keys[n - 1]->text, "key_99999");
    CHECK_STR(doc->root->items[n - 1]->text, "99999");
  }
  hq_ydoc_free(doc);
  printf("%d keys read in %.3f s\n", n, (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec));
  /* duplicates: of the third key after 100 000, and in a small mapping (the scan) */
  int sizes[2] = {n, 5};
  for (int k = 0; k < 2; k++) {
    write_map(path, sizes[k], 2);
    doc = hq_ydoc_read(path, &d);
    CHECK(doc == NULL && d.status == HQ_EINPUT && d.line == sizes[k] + 1 && d.column == 1 &&
          strstr(d.message, "duplicate key 'key_2' (first at line 3)"));
    if (doc) hq_ydoc_free(doc);
  }
  remove(path);
  CHECK_DONE();
}
