/* pc_test.h -- GSL-style check helpers: one line per check,
 * "PASS name got=... want=... tol=..." or "FAIL ...", and a summary line
 * "N passed, M failed" printed by pc_test_summary(), whose value is the exit
 * status of the test program.  Header-only; include it once per test program. */
#ifndef PC_TEST_H
#define PC_TEST_H

#include <math.h>
#include <stdarg.h>
#include <stdio.h>

static int pc_test_npass, pc_test_nfail;

/* Record a boolean check with a printf-style name. */
static void pc_test_ok(int ok, const char *fmt, ...)
{
    va_list ap;
    printf("%s ", ok ? "PASS" : "FAIL");
    va_start(ap, fmt);
    vprintf(fmt, ap);
    va_end(ap);
    printf("\n");
    if (ok) pc_test_npass++; else pc_test_nfail++;
}

/* Check |got - want| <= tol (absolute). */
__attribute__((unused)) static void pc_test_abs(double got, double want, double tol, const char *name)
{
    int ok = isfinite(got) && fabs(got - want) <= tol;
    pc_test_ok(ok, "%s got=%.10g want=%.10g tol=%.3g", name, got, want, tol);
}

/* Check |got - want| <= tol * max(|want|, tiny) (relative). */
__attribute__((unused)) static void pc_test_rel(double got, double want, double tol, const char *name)
{
    double scale = fabs(want) > 1e-300 ? fabs(want) : 1e-300;
    int ok = isfinite(got) && fabs(got - want) <= tol * scale;
    pc_test_ok(ok, "%s got=%.10g want=%.10g rtol=%.3g", name, got, want, tol);
}

/* Check lo <= got <= hi. */
__attribute__((unused)) static void pc_test_range(double got, double lo, double hi, const char *name)
{
    int ok = isfinite(got) && got >= lo && got <= hi;
    pc_test_ok(ok, "%s got=%.10g want=[%.6g,%.6g]", name, got, lo, hi);
}

/* Print the summary line; returns the exit status (0 when nothing failed). */
static int pc_test_summary(void)
{
    printf("%d passed, %d failed\n", pc_test_npass, pc_test_nfail);
    return pc_test_nfail ? 1 : 0;
}

#endif
