/* pc_elman.h -- Elman recurrent network, the Elman-LM baseline of the paper's
 * section 4.2 (the report's Table 4): scalar input u(t), hidden state
 *   h(t) = f(w_in u(t) + W_ctx h(t-1) + b),  f as eq. (5),  h(0) = h0 (default 0),
 *   y(t) = w_out . h(t) + b_out,
 * with the Jacobian of every output w.r.t. every parameter either (a) static, as
 * MATLAB's elmannet/staticderiv (h(t-1) treated as an external input) or (b) exact,
 * by forward-mode sensitivities through time (RTRL):
 *   S(t) = D(t) (E(t) + W_ctx S(t-1)),  S(0) = 0,  D = diag f'(pre),
 * where S = dh/dw and E(t) = d pre / dw at fixed h(t-1).
 *
 * Parameter layout (P = n_hid^2 + 3 n_hid + 1):
 *   [0, h)                 w_in[j]
 *   [h, h + h^2)           W_ctx, row-major: W_ctx[j*h + l] multiplies h_l(t-1) in node j
 *   [h + h^2, 2h + h^2)    b[j]
 *   [2h + h^2, 3h + h^2)   w_out[j]
 *   P - 1                  b_out
 * The first 2h + h^2 ("hidden") parameters are the ones S(t) differentiates. */
#ifndef PC_ELMAN_H
#define PC_ELMAN_H

#include <stddef.h>
#include "pc_rng.h"

/* Shape of an Elman network. */
typedef struct {
    size_t n_hid;  /* hidden (and context) nodes */
    double lambda; /* activation steepness of eq. (5); 2 = tansig */
} pc_elman;

/* Which Jacobian pc_elman_residual_jacobian computes. */
enum {
    PC_ELMAN_JAC_STATIC = 0, /* staticderiv: no recurrence in the derivative */
    PC_ELMAN_JAC_EXACT = 1   /* forward-mode sensitivities through time */
};

/* Set the shape of `net` (the weights are set by the pc_elman_init_* routines);
 * PC_EINVAL unless n_hid > 0 and lambda is finite and > 0. */
int pc_elman_shape(pc_elman *net, size_t n_hid, double lambda);

/* Number of parameters P = n_hid^2 + 3 n_hid + 1. */
size_t pc_elman_nparam(const pc_elman *net);

/* One time step: from h_prev[n_hid] and u, write h[n_hid] (must not alias h_prev)
 * and return y. */
double pc_elman_step(const pc_elman *net, const double *w, double u,
                     const double *h_prev, double *h);

/* Scratch for sequences of up to n samples: the hidden-state history and the
 * sensitivity matrices (2 x n_hid x (n_hid^2 + 2 n_hid) doubles). */
typedef struct pc_elman_workspace pc_elman_workspace;

/* Allocate a workspace; NULL if out of memory or a size is 0. */
pc_elman_workspace *pc_elman_workspace_alloc(size_t n_hid, size_t n);

/* Release a workspace; NULL is a no-op. */
void pc_elman_workspace_free(pc_elman_workspace *ws);

/* Run the sequence u[0..n-1] from the state h0 (NULL: zeros): outputs y[n]; if
 * h_last is not NULL it receives h(n) (so a test block can continue from the end
 * of the training block by passing it as the next h0; h_last may equal h0).
 * PC_EINVAL on NULL pointers, n = 0 or a workspace too small. */
int pc_elman_forward(const pc_elman *net, const double *w, const double *u, size_t n,
                     const double *h0, pc_elman_workspace *ws, double *y,
                     double *h_last);

/* Residuals r[t] = y(t) - d[t] over the sequence from h0 (NULL: zeros) and, if J
 * is not NULL, the n x P Jacobian (row-major) dy(t)/dw in mode PC_ELMAN_JAC_STATIC
 * or PC_ELMAN_JAC_EXACT.  In the exact mode h0 is a constant (S(0) = 0).  The
 * W_ctx S(t-1) product uses cblas_dgemm.  PC_EINVAL on NULL pointers, n = 0, an
 * unknown mode or a workspace too small. */
int pc_elman_residual_jacobian(const pc_elman *net, const double *w, const double *u,
                               const double *d, size_t n, const double *h0, int mode,
                               pc_elman_workspace *ws, double *r, double *J);

/* Every parameter uniform in [-a, a) from rng.  PC_EINVAL if a < 0 or not finite. */
int pc_elman_init_uniform(const pc_elman *net, double *w, double a, pc_rng *rng);

/* Nguyen-Widrow as initnw does for elmannet: the hidden layer sees u over
 * [u_lo, u_hi] and the context over tansig's output range [-1, 1]
 * (pc_nn_init_nw_layer with 1 + n_hid inputs); output layer uniform in [-1, 1).
 * PC_EINVAL unless u_lo < u_hi. */
int pc_elman_init_nw(const pc_elman *net, double *w, double u_lo, double u_hi,
                     pc_rng *rng);

/* Oscillator start: the context units in pairs, each pair's block of W_ctx a
 * rotation by 2 pi k / period (k = 1, 2, ... for pair k) scaled by `gain`, so
 * that near h = 0 the network is a bank of linear oscillators at the first
 * n_hid/2 harmonics of a base period given in samples (for the paper's data,
 * the span period L/v times the sampling rate: the frequencies come from the
 * line's geometry and speed, never from the data).  A gain just above 1 makes
 * each pair a slowly growing oscillation that the activation saturates into a
 * limit cycle.  The rest of W_ctx is zero (an odd last unit has no self-loop).
 * The input weights w_in start at zero, so the input is coupled in only as
 * training finds it useful; the biases b, uniform on [-bias_scale, bias_scale),
 * are the kick that starts the oscillators from h(0) = 0 and sets their phase;
 * w_out and b_out uniform on [-out_scale, out_scale).  Draw order: b, then
 * w_out and b_out.  PC_EINVAL unless period > 2 (a rotation of less than pi
 * per sample), gain > 0 and the scales are finite and >= 0. */
int pc_elman_init_oscillator(const pc_elman *net, double *w, double period, double gain,
                             double bias_scale, double out_scale, pc_rng *rng);

/* Random start with a given spectral radius: W_ctx uniform on [-1, 1) and
 * rescaled so that its largest eigenvalue modulus (LAPACK dgeev) is `radius`;
 * w_in and b uniform on [-in_scale, in_scale), w_out and b_out on
 * [-out_scale, out_scale).  PC_EINVAL unless radius > 0 and the scales are
 * finite and >= 0; PC_ENOMEM; PC_ENUMERIC if the eigensolver fails. */
int pc_elman_init_spectral(const pc_elman *net, double *w, double radius, double in_scale,
                           double out_scale, pc_rng *rng);

/* Context for pc_elman_lm_fn: one training sequence. */
typedef struct {
    const pc_elman *net;     /* the network shape */
    const double *u;         /* n inputs */
    const double *d;         /* n targets */
    size_t n;                /* sequence length */
    const double *h0;        /* initial state, NULL for zeros */
    int mode;                /* PC_ELMAN_JAC_STATIC or PC_ELMAN_JAC_EXACT */
    pc_elman_workspace *ws;  /* workspace for n samples */
} pc_elman_lm_ctx;

/* pc_lm_fn-compatible callback (ctx is a pc_elman_lm_ctx *). */
int pc_elman_lm_fn(void *ctx, const double *w, double *r, double *J);

#endif
