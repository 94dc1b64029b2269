/* pc_lm.h -- Levenberg-Marquardt with the semantics of MATLAB's trainlm, used
 * for the BP and Elman-LM baselines of the paper's section 4.2 and for any
 * model that can give residuals and a Jacobian.  It is the damped Gauss-Newton
 * core of pc_gn.h with beta = 1 and alpha = 0: each trial solves
 *   (J'J + mu I) dx = -J'r
 * (a Cholesky factorisation per trial, a failed one being a rejected trial; an
 * epoch with many rejections goes on with one tridiagonal reduction of J'J,
 * see pc_gn.h) and accepts the step if the MSE falls (mu *= mu_dec), else
 * mu *= mu_inc and retries while mu <= mu_max.  Residuals are r = y - d
 * (model minus target), J is dr/dw = dy/dw.  Optional validation-set early
 * stopping as trainlm: stop once the validation MSE has failed to improve on its
 * best for max_fail epochs (trainlm's val_fail counter: it resets when the
 * validation MSE reaches a new best, grows when it rises above the best, and
 * stays when it equals it), and return the weights of the best validation epoch. */
#ifndef PC_LM_H
#define PC_LM_H

#include <stddef.h>
#include "pc_gn.h"

/* Model callback: see pc_gn_fn. */
typedef pc_gn_fn pc_lm_fn;

/* Why training stopped: the pc_gn reasons, validation being the hook's. */
enum {
    PC_LM_STOP_EPOCHS = PC_GN_STOP_EPOCHS,       /* the epoch limit was reached */
    PC_LM_STOP_GOAL = PC_GN_STOP_GOAL,           /* the MSE fell to the goal */
    PC_LM_STOP_MIN_GRAD = PC_GN_STOP_MIN_GRAD,   /* ||J'r|| fell to min_grad */
    PC_LM_STOP_MU_MAX = PC_GN_STOP_MU_MAX,       /* mu reached mu_max */
    PC_LM_STOP_VAL_FAIL = PC_GN_STOP_HOOK,       /* max_fail validation failures */
    PC_LM_STOP_NONFINITE = PC_GN_STOP_NONFINITE, /* non-finite Jacobian or gradient */
    PC_LM_STOP_TRIALS = PC_GN_STOP_TRIALS,       /* PC_GN_MAX_TRIALS rejected trials in
                                                    one epoch, mu still below mu_max */
    PC_LM_STOP_ERROR = PC_GN_STOP_ERROR,         /* a callback returned an error */
    PC_LM_STOP_LAPACK = PC_GN_STOP_LAPACK        /* LAPACK refused its arguments */
};

/* Training parameters (defaults are trainlm's). */
typedef struct {
    size_t epochs;   /* epoch limit (trainlm: 1000; the paper's Elman: 300) */
    double goal;     /* stop when the MSE <= goal (trainlm: 0) */
    double mu0;      /* initial damping (trainlm: 0.001) */
    double mu_dec;   /* damping factor after an accepted step (0.1) */
    double mu_inc;   /* damping factor after a rejected step (10) */
    double mu_max;   /* stop when mu reaches this (1e10); finite */
    double mu_min;   /* floor applied after mu_dec, as trainlm's 1e-20; > 0 */
    double min_grad; /* stop when ||J'r|| <= min_grad (1e-7; 1e-5 in the paper's
                        era).  J'r is the gradient of SSE/2, the je of trainlm's
                        calcjejj. */
    size_t max_fail; /* validation failures allowed (trainlm: 6); ignored without
                        a validation callback.  0 turns validation stopping off:
                        the validation MSE is still recorded, training runs to its
                        other stopping tests and returns the last accepted weights
                        (trainlm would stop at epoch 0) */
} pc_lm_param;

/* Fill `p` with the trainlm defaults listed above. */
void pc_lm_param_default(pc_lm_param *p);

/* Per-epoch record; every array pointer may be NULL, otherwise it must hold
 * epochs+1 entries: entry 0 is the initial state, entry e the state after epoch e. */
typedef struct {
    double *mse;      /* training MSE = SSE/N */
    double *mu;       /* damping after the epoch (entry 0: mu0) */
    double *grad;     /* ||J'r|| at the weights after the epoch (NAN if not computed) */
    double *val_mse;  /* validation MSE (only with a validation callback) */
    size_t *n_reject; /* rejected trial steps within the epoch, failed
                         factorisations included (entry 0: 0) */
    size_t *n_fail;   /* failed factorisations within the epoch (entry 0: 0) */
    /* Optional observer, called at entry 0 and after every epoch with the
     * current weights and training MSE (progress output, checkpoint scoring);
     * a non-zero return stops training with that error (PC_LM_STOP_ERROR). */
    int (*observe)(void *ctx, size_t epoch, const double *w, double mse);
    void *observe_ctx;
    size_t n_epochs;  /* output: epochs completed */
    size_t best_epoch;/* output: epoch whose weights were returned */
    int stop;         /* output: a PC_LM_STOP_* reason */
    size_t n_trials;  /* output: trial steps over all epochs */
    size_t n_fail_total; /* output: failed factorisations over all epochs */
    size_t n_reduced; /* output: epochs that went on in the reduced form */
} pc_lm_record;

/* Scratch for problems of N residuals, P parameters and N_val validation
 * residuals (0 for none). */
typedef struct pc_lm_workspace pc_lm_workspace;

/* Allocate a workspace; NULL if out of memory, n or p is 0, or the sizes
 * overflow (see pc_gn_workspace_alloc). */
pc_lm_workspace *pc_lm_workspace_alloc(size_t n, size_t p, size_t n_val);

/* Release a workspace; NULL is a no-op. */
void pc_lm_workspace_free(pc_lm_workspace *ws);

/* Train w[p] in place on the n residuals of `fn`.  `val_fn` (may be NULL) gives
 * the n_val validation residuals (it is called with J = NULL).  `rec` may be
 * NULL.  On return, for every stop reason and every error after the start, w
 * holds the last accepted weights, or with a validation callback the weights
 * of the best validation epoch, and rec is filled with its stop reason.
 * Returns 0 for every stop reason but PC_LM_STOP_ERROR; PC_EINVAL on NULL
 * required pointers, zero sizes, a workspace too small or parameters out of
 * range (mu0 <= 0, mu_dec not in (0,1), mu_inc <= 1 or not finite, mu_max <
 * mu0 or not finite, mu_min <= 0, min_grad < 0, goal < 0 or NaN), with
 * nothing changed; PC_ENUMERIC if the initial residuals are not finite (w
 * unchanged); any error of the callbacks (PC_LM_STOP_ERROR); PC_ENUMERIC for
 * PC_LM_STOP_LAPACK. */
int pc_lm_train(pc_lm_fn fn, void *ctx, size_t n, size_t p, double *w,
                const pc_lm_param *par, pc_lm_fn val_fn, void *val_ctx, size_t n_val,
                pc_lm_workspace *ws, pc_lm_record *rec);

#endif
