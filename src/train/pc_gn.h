/* pc_gn.h -- the damped Gauss-Newton (Levenberg-Marquardt) core on which
 * pc_lm (MATLAB's trainlm, section 4.2 of the paper) and pc_trainbr (trainbr)
 * are written.  It minimises
 *     F(w) = beta * SSE(w) + alpha * SSW(w),   SSE = sum_k r_k^2,  SSW = sum_p w_p^2,
 * for residuals r = y - d of a model callback, by the steps
 *     (beta J'J + (alpha + mu) I) dx = -(beta J'r + alpha w).
 * Once per epoch J'J is formed (cblas_dsyrk).  Each trial mu first solves by a
 * Cholesky factorisation (LAPACK dpotrf, dpotrs); a factorisation that fails
 * (the matrix is not positive definite to working precision) is a rejected
 * trial.  After PC_GN_CHOL_TRIALS rejected trials in one epoch, or a failed
 * factorisation, the epoch goes on in a reduced form: J'J = Q T Q' (dsytrd,
 * once), then per trial the tridiagonal system (beta T + (alpha + mu) I) y =
 * Q'g (dptsv) and the step Q y (dormtr), O(P^2) a trial and no eigenvectors.
 * A tridiagonal factorisation that fails is a rejected trial too.  A trial is
 * accepted only if F falls (a non-finite trial never does); then mu *= mu_dec
 * (floored at mu_min); otherwise mu *= mu_inc and the next trial is tried while
 * mu <= mu_max, at most PC_GN_MAX_TRIALS trials an epoch (an epoch that reaches
 * them ends training: PC_GN_STOP_TRIALS).  An epoch is one pass of this loop,
 * accepted or not.
 *
 * Before every step the epoch hook (may be NULL) sees the state and may change
 * beta and alpha (trainbr's MacKay updates) or ask to stop (trainlm's
 * validation check); then the stopping tests run in this order: goal, epoch
 * limit, min_grad, mu_max, the hook's request. */
#ifndef PC_GN_H
#define PC_GN_H

#include <stddef.h>

/* Model callback: for parameters w[P] fill the residuals r[N] = y - d and,
 * when J is not NULL, the Jacobian J[N*P] (row-major, J[k*P+p] = d r_k / d w_p).
 * Returns 0 or a negative pc_err code. */
typedef int (*pc_gn_fn)(void *ctx, const double *w, double *r, double *J);

/* Rejected Cholesky trials after which an epoch goes on in the reduced form.
 * The reduction costs about as much as five factorisations (dsytrd's 4/3 P^3
 * flops against dpotrf's P^3/3; 5.1 ms against 1.0 ms measured at P = 461), so
 * switching after five rejections never costs an epoch more than twice what
 * the better of the two ways, chosen in hindsight, would have cost. */
#define PC_GN_CHOL_TRIALS 5

/* Trials allowed in one epoch.  With mu_inc >= 1.08 the whole default range
 * mu_min = 1e-20 .. mu_max = 1e10 takes fewer; a mu_inc closer to 1, which
 * could take billions of trials, stops with PC_GN_STOP_TRIALS. */
#define PC_GN_MAX_TRIALS 1000

/* Why training stopped (the `stop` field of pc_gn_record). */
enum {
    PC_GN_STOP_EPOCHS = 1,    /* the epoch limit was reached */
    PC_GN_STOP_GOAL = 2,      /* SSE/N fell to the goal */
    PC_GN_STOP_MIN_GRAD = 3,  /* ||beta J'r + alpha w|| <= min_grad */
    PC_GN_STOP_MU_MAX = 4,    /* mu reached mu_max: no trial up to mu_max lowered F */
    PC_GN_STOP_HOOK = 5,      /* the epoch hook asked to stop (trainlm: validation) */
    PC_GN_STOP_NONFINITE = 6, /* the Jacobian, the gradient or J'J is not finite at
                                 the current weights */
    PC_GN_STOP_TRIALS = 7,    /* PC_GN_MAX_TRIALS trials of one epoch were rejected
                                 with mu still below mu_max */
    PC_GN_STOP_ERROR = 8,     /* the model callback or the hook returned an error,
                                 which pc_gn_train returns */
    PC_GN_STOP_LAPACK = 9     /* a LAPACK routine refused its arguments (a bug, never
                                 seen): pc_gn_train returns PC_ENUMERIC */
};

/* Name of a stop reason ("epoch limit", "mu_max", ...); "" for 0. */
const char *pc_gn_stop_name(int stop);

/* Parameters. */
typedef struct {
    size_t epochs;   /* epoch limit */
    double goal;     /* stop when SSE/N <= goal; a negative goal disables the test */
    double mu0;      /* initial damping, > 0 */
    double mu_dec;   /* factor after an accepted step, in (0, 1) */
    double mu_inc;   /* factor after a rejected trial, > 1 and finite */
    double mu_max;   /* largest damping tried, finite and >= mu0; stop when mu >= mu_max */
    double mu_min;   /* floor applied after mu_dec, > 0 (so that mu_inc can raise mu
                        again: mu never underflows to 0) */
    double min_grad; /* stop when the gradient norm <= min_grad, >= 0 */
} pc_gn_param;

/* Scratch for N residuals and P parameters. */
typedef struct pc_gn_workspace pc_gn_workspace;

/* What the epoch hook sees. */
typedef struct {
    size_t epoch;       /* epochs completed (0: before the first) */
    const double *w;    /* current weights (the last accepted point), P values */
    size_t n, p;        /* residuals, parameters */
    double sse, ssw;    /* SSE and SSW at w */
    double mu;          /* damping for the next epoch */
    int accepted;       /* 1 if the last epoch's step was accepted (0 at epoch 0) */
    pc_gn_workspace *ws;/* the core's workspace, which holds the J'J of the last
                           epoch's starting weights (for pc_gn_trace_inverse) */
} pc_gn_state;

/* tr((beta J'J + alpha I)^-1) for the J'J the last epoch's steps were computed
 * with (the Gauss-Newton Hessian/2 at that epoch's starting weights), for a
 * hook (trainbr's effective number of parameters): from the Cholesky factor L
 * as ||L^-1||_F^2 (dpotrf, dtrtri), or, when the matrix is not positive
 * definite to working precision, from J'J's eigenvalues (dsytrd, dsterf;
 * no eigenvectors), those below zero (rounding) taken as zero.  Uses the
 * workspace's scratch, not the J'J.  Returns 0; PC_EINVAL at epoch 0 (no J'J
 * yet), for beta <= 0 or alpha < 0; PC_ENUMERIC if the eigenvalues fail or the
 * trace is not finite (alpha = 0 and an eigenvalue of J'J computed as 0). */
int pc_gn_trace_inverse(const pc_gn_state *st, double beta, double alpha, double *tr);

/* Epoch hook: may set *beta, *alpha (the weights of F for the coming epoch) and
 * *stop = 1 to end training; returns 0 or a negative pc_err code. */
typedef int (*pc_gn_hook)(void *hctx, const pc_gn_state *st, double *beta, double *alpha,
                          int *stop);

/* Per-epoch record; each array pointer may be NULL or hold epochs+1 entries:
 * entry 0 is the initial state, entry e the state after epoch e. */
typedef struct {
    double *mse;      /* SSE/N */
    double *mu;       /* damping after the epoch (entry 0: mu0) */
    double *grad;     /* gradient norm ||beta J'r + alpha w|| at the weights after the
                         epoch (NAN when training stopped before it was computed) */
    size_t *n_reject; /* rejected trials within the epoch, failed factorisations
                         included (entry 0: 0) */
    size_t *n_fail;   /* failed factorisations (Cholesky or tridiagonal) within the
                         epoch, each also a rejected trial (entry 0: 0) */
    size_t n_epochs;  /* output: epochs completed */
    int stop;         /* output: a PC_GN_STOP_* reason */
    size_t n_trials;  /* output: trial steps over all epochs */
    size_t n_fail_total; /* output: failed factorisations over all epochs */
    size_t n_reduced; /* output: epochs that went on in the reduced form */
} pc_gn_record;

/* Allocate a workspace; NULL if out of memory, n or p is 0, or N*P or P*P
 * doubles would not fit in memory (size overflow) or P or N exceeds LAPACK's
 * int. */
pc_gn_workspace *pc_gn_workspace_alloc(size_t n, size_t p);

/* Release a workspace; NULL is a no-op. */
void pc_gn_workspace_free(pc_gn_workspace *ws);

/* Train w[p] in place from the starting weights beta, alpha (the hook may
 * change them at epoch 0).  On return w holds the last accepted weights (the
 * starting ones if no step was accepted), whatever the reason, and rec (may be
 * NULL) is filled up to rec->n_epochs with rec->stop set.  Returns 0 for every
 * stop reason but PC_GN_STOP_ERROR and PC_GN_STOP_LAPACK; PC_EINVAL on NULL
 * required pointers, zero sizes, a workspace too small or parameters out of
 * range (nothing is changed); PC_ENUMERIC if the initial residuals or weights
 * are not finite (w unchanged, rec->stop = PC_GN_STOP_NONFINITE) or for
 * PC_GN_STOP_LAPACK; a callback's or hook's error code (rec->stop =
 * PC_GN_STOP_ERROR). */
int pc_gn_train(pc_gn_fn fn, void *ctx, size_t n, size_t p, double *w,
                const pc_gn_param *par, double beta, double alpha, pc_gn_hook hook,
                void *hctx, pc_gn_workspace *ws, pc_gn_record *rec);

#endif
