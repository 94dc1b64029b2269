/* pc_act.h -- the hidden activation of eq. (5) of the paper, written once for
 * every module that evaluates it (pc_nn, pc_elman, the NARX-R trainer pc_sgdreg):
 *   f(x) = 2/(1+exp(-lambda x)) - 1 = tanh(lambda x/2),
 * evaluated in the form that keeps its relative accuracy near 0,
 *   f(x) = -expm1(-lambda x) / (2 + expm1(-lambda x)),
 * at |x|, with the sign of x put back (f is odd; see pc_act_eval).
 *
 * Why its own expm1: the NARX-R trainer evaluates f in a loop that gcc vectorises
 * (in its AVX2 variant), the other modules call it one value at a time, and
 * every one of them must return the same bits for the same argument.  A libm call
 * cannot give that (glibc's vector and scalar expm1 differ, and a vector loop
 * would not vectorise with a call in it), so expm1 is written here in plain C
 * arithmetic: range reduction, a fixed polynomial and branch-free selects, no
 * FMA (the package builds with -ffp-contract=off, no fast-math).  Scalar and
 * vector code therefore perform the same IEEE operations in the same order, and
 * the result is the same on every x86-64 (and any IEEE binary64 machine).
 * fabs and copysign are bit operations that gcc expands inline (no libm call).
 *
 * Accuracy (tests/test_nn.c measures it against long-double expm1l/tanhl over a
 * dense range, and against libm's expm1 and tanh): pc_act_expm1 within 2 ulp
 * relative everywhere (measured 1.5), pc_act_eval within 3 ulp relative
 * (measured 2.5, near |f| = 1 where the rounding of e counts twice; about 2 ulp
 * for |x| < 0.25), including tiny and subnormal arguments; f saturates to +-1
 * exactly where tanh rounds to +-1. */
#ifndef PC_ACT_H
#define PC_ACT_H

#include <math.h>
#include <stdint.h>
#include <string.h>

/* Below this argument expm1(t) rounds to -1 (e^t < 2^-54 for t < -37.43), so
 * the argument is clamped there; the clamp changes no result. */
#define PC_ACT_EXPM1_TLO (-40.0)
/* Above this argument expm1(t) overflows (t > 709.78); clamping to it keeps the
 * exponent arithmetic in range and still yields +inf. */
#define PC_ACT_EXPM1_THI 710.0

/* Bit pattern of a double and back (memcpy: well defined, and gcc turns it into
 * a register move that vectorises). */
static inline uint64_t pc_act_bits_(double v)
{
    uint64_t u;
    memcpy(&u, &v, sizeof u);
    return u;
}
static inline double pc_act_double_(uint64_t u)
{
    double v;
    memcpy(&v, &u, sizeof v);
    return v;
}

/* c ? a : b as a bit mask, so that gcc if-converts it: with ?: on doubles gcc
 * duplicates the arithmetic that follows into each branch (one of them constant
 * folded), and under the default -ftrapping-math it then cannot vectorise. */
static inline double pc_act_select_(int c, double a, double b)
{
    const uint64_t m = -(uint64_t)(c != 0);
    return pc_act_double_((pc_act_bits_(a) & m) | (pc_act_bits_(b) & ~m));
}

/* The common part of pc_act_expm1 below: t (already clamped) = k ln2 + r with
 * k = nearest integer to t/ln2, |r| <= ln2/2 (ln2 split in two parts, Cody-Waite,
 * with the rounding error cr of r carried as a first-order correction);
 * *kd receives k and the return value is expm1(r + cr), by the Taylor polynomial
 * of degree 13 (truncation below 0.1 ulp on |r| <= ln2/2; the constants 1/n! are
 * rounded once, by the compiler). */
static inline double pc_act_expm1_reduced_(double tc, double *kd_out)
{
    const double inv_ln2 = 0x1.71547652b82fep0;
    const double ln2_hi = 0x1.62e42fee00000p-1; /* 32 trailing zero bits: k*ln2_hi exact */
    const double ln2_lo = 0x1.a39ef35793c76p-33;
    const double shift = 0x1.8p52; /* adding it rounds to an integer */
    const double kd = (tc * inv_ln2 + shift) - shift;
    const double hi = tc - kd * ln2_hi, lo = kd * ln2_lo; /* hi exact (Sterbenz) */
    const double r = hi - lo;
    const double cr = (hi - r) - lo; /* the rounding error of r: t = k ln2 + r + cr */
    /* expm1(r) = r + r^2 q(r), q(r) = 1/2! + r/3! + ... + r^11/13!, by Estrin's
     * scheme (pairs, then powers r^2, r^4, r^8): a third of Horner's latency,
     * which the trainer waits for once a sample; the terms fall fast enough for
     * the order of summation to cost no accuracy. */
    const double r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
    const double q01 = 1.0 / 2.0 + r * (1.0 / 6.0);              /* 1/2!, 1/3! */
    const double q23 = 1.0 / 24.0 + r * (1.0 / 120.0);           /* 1/4!, 1/5! */
    const double q45 = 1.0 / 720.0 + r * (1.0 / 5040.0);         /* 1/6!, 1/7! */
    const double q67 = 1.0 / 40320.0 + r * (1.0 / 362880.0);     /* 1/8!, 1/9! */
    const double q89 = 1.0 / 3628800.0 + r * (1.0 / 39916800.0); /* 1/10!, 1/11! */
    const double qab = 1.0 / 479001600.0 + r * (1.0 / 6227020800.0); /* 1/12!, 1/13! */
    const double q03 = q01 + r2 * q23, q47 = q45 + r2 * q67, q8b = q89 + r2 * qab;
    const double q = (q03 + r4 * q47) + r8 * q8b;
    *kd_out = kd;
    /* expm1(r + cr) = expm1(r) + cr e^r, to first order in cr */
    return r + (r2 * q + (cr + cr * r));
}

/* 2^kd for an integer-valued kd with -1022 <= kd <= 1023, from the exponent bits
 * (kd + shift keeps kd in its low bits; the high bits of shift fall off the top
 * in the shift left). */
static inline double pc_act_pow2_(double kd)
{
    return pc_act_double_((pc_act_bits_(kd + 0x1.8p52) + 1023u) << 52);
}

/* expm1(t) = e^t - 1 for any double t, in plain arithmetic (see above):
 * expm1(t) = 2^k expm1(r) + (2^k - 1), for k > 0 as
 * 2 * (2^(k-1) expm1(r) + (2^(k-1) - 1/2)), so that 2^k never overflows before
 * the final doubling.  Special values: expm1(+-0) = +-0, subnormal t gives t,
 * t < -40 gives -1, t >= 709.79 and +inf give +inf, -inf gives -1, NaN gives
 * NaN. */
static inline double pc_act_expm1(double t)
{
    double tc = pc_act_select_(t < PC_ACT_EXPM1_TLO, PC_ACT_EXPM1_TLO, t); /* NaN passes */
    tc = pc_act_select_(tc > PC_ACT_EXPM1_THI, PC_ACT_EXPM1_THI, tc);
    double kd;
    const double p = pc_act_expm1_reduced_(tc, &kd);
    /* kd is an integer in [-58, 1025] here; pos = [k > 0] in {0, 1}, and the
     * arithmetic on it below is exact */
    const double pos = pc_act_select_(kd > 0.0, 1.0, 0.0);
    const double s = pc_act_pow2_(kd - pos);
    const double e = (1.0 + pos) * (s * p + (s - (1.0 - 0.5 * pos)));
    /* e has the sign of t already, except that the sums above turn -0 into +0 */
    return copysign(e, t);
}

/* pc_act_expm1 for t <= 0 (or NaN), with the same bits, minus the steps that
 * only t > 0 needs (the upper clamp, the k > 0 form): for k <= 0 the general
 * form multiplies by 1 and subtracts 1 - 0, so both give s p + (s - 1). */
static inline double pc_act_expm1_nonpos_(double t)
{
    const double tc = pc_act_select_(t < PC_ACT_EXPM1_TLO, PC_ACT_EXPM1_TLO, t);
    double kd;
    const double p = pc_act_expm1_reduced_(tc, &kd);
    const double s = pc_act_pow2_(kd);
    return copysign(s * p + (s - 1.0), t);
}

/* f(x) = tanh(lambda x/2) of eq. (5) for lambda > 0.  f is odd, so it is
 * evaluated at |x|, where expm1(-lambda |x|) lies in [-1, 0] and the
 * denominator in [1, 2] (no overflow, no cancellation), and the sign of x is put
 * back: f(-x) = -f(x) bit for bit.  f(+-inf) = +-1, f(+-0) = +-0, f(NaN) = NaN;
 * f = +-1 exactly for |lambda x| > 37.1, which is the correctly rounded value
 * from |lambda x| > 38.12 on (tanh(u) rounds to +-1 for |u| > 19.06) and 1 ulp
 * from it in between. */
static inline double pc_act_eval(double lambda, double x)
{
    const double e = pc_act_expm1_nonpos_(-lambda * fabs(x));
    return copysign(-e / (2.0 + e), x);
}

#endif
