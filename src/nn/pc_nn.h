/* pc_nn.h -- one-hidden-layer feed-forward network with the paper's hidden
 * activation f(x) = 2/(1+exp(-lambda*x)) - 1 (eq. 5; lambda = 2 is MATLAB's tansig)
 * and one linear output: forward pass, back-propagated gradient, Jacobian rows, and
 * Nguyen-Widrow / uniform initialisation.  Used by the BP baseline and by NARX-R.
 *
 * Parameter vector layout (P = n_hid*n_in + 2*n_hid + 1 doubles, flat):
 *   w[0 .. n_hid*n_in-1]                 hidden weights W1, row-major n_hid x n_in:
 *                                        W1[j*n_in + i] multiplies input i in node j
 *   w[n_hid*n_in .. +n_hid-1]            hidden biases b1[j]
 *   w[n_hid*n_in+n_hid .. +n_hid-1]      output weights w2[j]
 *   w[P-1]                               output bias b2
 * so y = b2 + sum_j w2[j] * f(sum_i W1[j][i] x[i] + b1[j]). */
#ifndef PC_NN_H
#define PC_NN_H

#include <stddef.h>
#include "pc_rng.h"

/* Shape of a network; the parameters live in a separate flat vector. */
typedef struct {
    size_t n_in;    /* number of inputs (regressor columns) */
    size_t n_hid;   /* number of hidden nodes */
    double lambda;  /* activation steepness of eq. (5); 2 gives tanh exactly */
} pc_nn;

/* Default steepness: lambda = 2 makes f(x) = tanh(x), MATLAB's tansig. */
#define PC_NN_LAMBDA_TANSIG 2.0

/* Set the shape of `net` (sizes and steepness; the weights are set by the
 * pc_nn_init_* routines); PC_EINVAL unless both sizes are positive, the
 * parameter vector's size in bytes fits a size_t, and lambda is finite and > 0. */
int pc_nn_shape(pc_nn *net, size_t n_in, size_t n_hid, double lambda);

/* Number of parameters P (weights and biases) of the layout above. */
size_t pc_nn_nparam(const pc_nn *net);

/* Number of weights N_w (biases excluded, as E_W of eq. 8): n_hid*n_in + n_hid. */
size_t pc_nn_nweight(const pc_nn *net);

/* Offsets of the four blocks of the parameter vector (see the layout above). */
size_t pc_nn_off_b1(const pc_nn *net);
size_t pc_nn_off_w2(const pc_nn *net);
size_t pc_nn_off_b2(const pc_nn *net);

/* The activation f(x) = 2/(1+exp(-lambda x)) - 1 of eq. (5) (= tanh(lambda x/2);
 * lambda = 2 is tanh), evaluated as pc_act.h does it for every module, in the
 * accurate form -expm1(-lambda x) / (2 + expm1(-lambda x)) with a plain-C
 * expm1 (within a few ulps, exactly +-1 beyond |lambda x| of about 37). */
double pc_nn_act(double lambda, double x);

/* Output for one input row x[n_in]; if `hid` is not NULL it receives the n_hid
 * hidden outputs. */
double pc_nn_forward(const pc_nn *net, const double *w, const double *x, double *hid);

/* Outputs y[n] for the n input rows of X (row-major n x n_in).
 * PC_EINVAL on NULL pointers. */
int pc_nn_forward_rows(const pc_nn *net, const double *w, const double *X, size_t n,
                       double *y);

/* Jacobian row jrow[P] = d y / d w for input row x, by back-propagation; returns
 * the output y.  `hid` is scratch of n_hid doubles. */
double pc_nn_jacobian_row(const pc_nn *net, const double *w, const double *x,
                          double *hid, double *jrow);

/* Residuals r[n] = y - d and (if J is not NULL) Jacobian J (row-major n x P,
 * J[k*P+p] = d y_k / d w_p) over the n rows of X; `hid` is scratch of n_hid.
 * PC_EINVAL on NULL required pointers or n = 0. */
int pc_nn_residual_jacobian(const pc_nn *net, const double *w, const double *X,
                            const double *d, size_t n, double *hid, double *r,
                            double *J);

/* Gradient grad[P] of E = 1/2 sum_k (d_k - y_k)^2 over the n rows of X by
 * back-propagation; stores E in *sse_half if not NULL.  `hid` is scratch of n_hid.
 * PC_EINVAL on NULL required pointers or n = 0. */
int pc_nn_grad(const pc_nn *net, const double *w, const double *X, const double *d,
               size_t n, double *hid, double *grad, double *sse_half);

/* Every parameter uniform in [-a, a) from `rng` (in layout order).
 * PC_EINVAL if a is negative or not finite. */
int pc_nn_init_uniform(const pc_nn *net, double *w, double a, pc_rng *rng);

/* Nguyen-Widrow initialisation as MATLAB's initnw, for inputs that range over
 * [in_lo, in_hi] (e.g. 0 and 1 after eq. 13 normalisation).  Hidden layer: rows of
 * W1 are random directions (uniform [-1,1] then normalised to unit length) scaled by
 * 0.7*n_hid^(1/n_in), biases spread evenly over [-mag, mag] with the sign of the
 * row's first weight, both mapped from net-input range [-1,1] to the activation's
 * active range [-4/lambda, 4/lambda] (MATLAB tansig: [-2,2]) and from input range
 * [in_lo,in_hi] to [-1,1].  Output layer (linear, no finite active range): uniform
 * in [-1,1) as initnw does for purelin.  PC_EINVAL unless in_lo < in_hi.
 * Draw order: W1 row by row, then w2 and b2. */
int pc_nn_init_nw(const pc_nn *net, double *w, double in_lo, double in_hi,
                  pc_rng *rng);

/* Nguyen-Widrow for one tansig-like layer of n_hid nodes fed by n_in inputs, the
 * routine behind pc_nn_init_nw (and the Elman hidden layer): input i ranges over
 * [in_lo[i*stride], in_hi[i*stride]] (stride 0: one range for all inputs); an
 * input with an empty range (lo == hi) gets zero weights and is not counted in
 * the n_in of the magnitude 0.7*n_hid^(1/n_in), as initnw drops constant inputs.
 * W is row-major n_hid x n_in with row stride ldw (>= n_in), b has n_hid entries.
 * PC_EINVAL on NULL pointers, lambda <= 0, a range with lo > hi or non-finite. */
int pc_nn_init_nw_layer(size_t n_hid, size_t n_in, double lambda, const double *in_lo,
                        const double *in_hi, size_t stride, double *W, size_t ldw,
                        double *b, pc_rng *rng);

/* Context for pc_nn_lm_fn: a feed-forward net trained on fixed rows (BP, or NARX
 * in series-parallel form). */
typedef struct {
    const pc_nn *net; /* the network shape */
    const double *X;  /* n x n_in regressor rows */
    const double *d;  /* n targets */
    size_t n;         /* number of rows */
    double *hid;      /* scratch of n_hid doubles */
} pc_nn_lm_ctx;

/* pc_lm_fn-compatible callback (ctx is a pc_nn_lm_ctx *): residuals r = y - d and,
 * if J is not NULL, the n x P Jacobian. */
int pc_nn_lm_fn(void *ctx, const double *w, double *r, double *J);

#endif
