/* pc_poly.h -- polynomial NARX models and their term selection by forward
 * regression orthogonal least squares (FROLS) with the error reduction ratio
 * (Billings, "Nonlinear System Identification: NARMAX Methods in the Time,
 * Frequency, and Spatio-Temporal Domains", Wiley 2013, chapter 3), the core
 * method of SysIdentPy:
 *   y(t) = sum_j theta_j prod_{f in term j} x_f(t),
 * x(t) the tapped-delay-line regressor of pc_tdl (input taps u(t-NK)..,
 * fed-back outputs y(t-1)..), each term a monomial of degree 0..3 in those
 * taps (degree 0: the constant).  FROLS picks, one at a time, the candidate
 * term whose part orthogonal to the terms already chosen explains the largest
 * share of the output's energy d'd (its ERR); the number of terms is the
 * minimum of an information criterion over the steps; the coefficients follow
 * from the orthogonalisation by back substitution.  The fitted model runs as a
 * pc_narx_predictor (one-step, k-step, free run, and free-run training with
 * the exact Jacobian, pc_narx.h). */
#ifndef PC_POLY_H
#define PC_POLY_H

#include <stddef.h>
#include "pc_narx.h"
#include "pc_tdl.h"

/* Highest degree of a term. */
#define PC_POLY_MAX_DEGREE 3

/* A term: up to PC_POLY_MAX_DEGREE factors, each 1 + the 0-based regressor
 * column (pc_tdl order: inputs first, then feedback), in non-increasing order,
 * 0 for an unused place; all 0 is the constant term. */
typedef struct {
    unsigned f[PC_POLY_MAX_DEGREE];
} pc_poly_term;

/* A polynomial model's shape: its regressor width and its terms (not owned). */
typedef struct {
    size_t n_in;                /* pc_tdl_ncols of the delay line */
    size_t n_terms;             /* number of terms (= parameters) */
    const pc_poly_term *terms;  /* n_terms terms */
} pc_poly;

/* Degree of a term (its number of factors). */
size_t pc_poly_term_degree(const pc_poly_term *t);

/* Check a term against a regressor width: factors in 1..n_in, non-increasing,
 * zeros last.  1 if valid. */
int pc_poly_term_valid(const pc_poly_term *t, size_t n_in);

/* Number of candidate terms of degree 0..degree in n_in regressors,
 * C(n_in + degree, degree), or 0 for degree > PC_POLY_MAX_DEGREE or overflow. */
size_t pc_poly_ncandidates(size_t n_in, size_t degree);

/* Write the candidates to out (pc_poly_ncandidates entries): the constant,
 * then degree 1, 2, 3, each in increasing lexicographic order of its factors
 * (largest first).  PC_EINVAL for a degree above PC_POLY_MAX_DEGREE or n_in
 * above 65535. */
int pc_poly_candidates(size_t n_in, size_t degree, pc_poly_term *out);

/* The term's name in `buf` (cap bytes), SysIdentPy's style, for the delay
 * line tdl: "1", "y(k-1)", "u(k-2)y(k-1)", "u(k-1)^2". */
void pc_poly_term_name(const pc_poly_term *t, const pc_tdl *tdl, char *buf, size_t cap);

/* The polynomial as a one-step predictor (pc_narx.h); `poly` must outlive *p
 * (P = n_terms; eval and grad are the same arithmetic).  PC_EINVAL on NULL
 * pointers, no terms or an invalid term. */
int pc_narx_predictor_poly(pc_narx_predictor *p, const pc_poly *poly);

/* How the number of terms is chosen. */
enum {
    PC_FROLS_AIC = 0,   /* N ln(RSS/N) + 2 n */
    PC_FROLS_BIC = 1,   /* N ln(RSS/N) + n ln N */
    PC_FROLS_FPE = 2,   /* N ln(RSS/N) + N ln((N + n) / (N - n)) */
    PC_FROLS_FIXED = 3  /* max_terms terms (or fewer, if the candidates run out) */
};

/* FROLS settings. */
typedef struct {
    size_t degree;      /* highest degree, 1..PC_POLY_MAX_DEGREE */
    size_t max_terms;   /* steps of the forward selection (SysIdentPy's n_info_values) */
    int criterion;      /* PC_FROLS_* */
} pc_frols_param;

/* FROLS outcome; the arrays are the caller's, max_terms entries each. */
typedef struct {
    size_t n_rows;        /* regression rows N (the targets of every segment) */
    size_t n_candidates;  /* candidate terms */
    size_t n_steps;       /* terms selected: max_terms, or fewer if the candidates
                             ran out, became dependent, or the fit reached
                             rounding (residual energy below 1e-13 of d'd) */
    size_t n_terms;       /* terms of the model: the criterion's minimum over
                             1..n_steps */
    pc_poly_term *terms;  /* the terms in the order chosen */
    double *err;          /* the ERR of each step */
    double *crit;         /* the criterion after each step (FIXED: AIC) */
    double *theta;        /* the n_terms coefficients of the model */
} pc_frols_result;

/* Run FROLS on the series-parallel rows of the segments (pc_tdl_build on each;
 * delay lines never cross a segment), targets y.  r's arrays must hold
 * p->max_terms entries.  Returns 0; PC_EINVAL (NULL pointers, degree 0 or above
 * the maximum, max_terms 0, segments without targets); PC_ESHORT (fewer rows
 * than max_terms + 1, or targets that do not fit the delay lines); PC_ENOMEM
 * (including a candidate matrix too large to hold). */
int pc_frols(const pc_tdl *tdl, const pc_narx_segment *seg, size_t n_seg, const pc_frols_param *p,
             pc_frols_result *r);

#endif
