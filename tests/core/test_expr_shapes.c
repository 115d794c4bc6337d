/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The evaluation fast paths of expressions give the stack machine's values: squares are the
 * correctly rounded x*x (written x^2 or pow(x, 2)), "k - x^2" gets its own shape, and the other
 * shapes (variable, abs, x*k, x/k) are recognised. */
#include "check.h"
#include "hqkit/core/expr.h"

static int lookup(const char *name, int len, void *ctx)
{
  (void)ctx;
  if (len == 4 && strncmp(name, "beta", 4) == 0) return 0;
  if (len == 5 && strncmp(name, "alpha", 5) == 0) return 1;
  return -1;
}

static hq_expr compile(const char *text)
{
  hq_expr e;
  char err[200];
  int off;
  memset(&e, 0, sizeof e);
  CHECK(hq_expr_compile(&e, text, lookup, NULL, &off, err, sizeof err) == HQ_OK);
  return e;
}

int main(void)
{
  const double samples[] = {0.1, -0.0523598776, 0.3, 1e-3, 0.7071067811865476, -2.5, 1.0 / 3.0};
  hq_expr sq = compile("beta^2"), pw = compile("pow(beta, 2)"), ksq = compile("1 - beta^2");
  CHECK(ksq.shape == HQ_EXPR_K_SUB_SQ);
  for (size_t i = 0; i < sizeof samples / sizeof samples[0]; i++) {
    double v[2] = {samples[i], 0.2}, b = samples[i];
    CHECK(hq_expr_eval(&sq, v) == b * b);       /* exactly the rounded product */
    CHECK(hq_expr_eval(&pw, v) == b * b);
    CHECK(hq_expr_eval(&ksq, v) == 1.0 - b * b);
  }
  CHECK(compile("alpha").shape == HQ_EXPR_VAR);
  CHECK(compile("abs(beta)").shape == HQ_EXPR_ABS);
  hq_expr dk = compile("beta / 20deg");
  CHECK(dk.shape == HQ_EXPR_DIV_K);
  double v[2] = {0.1, 0};
  CHECK_ABS(hq_expr_eval(&dk, v), 0.1 / (20 * M_PI / 180), 1e-15);
  CHECK_DONE();
}
