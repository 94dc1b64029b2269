/* pc_sgdreg.h -- the paper's "regularization algorithm" (section 3, eqs. 6-12):
 * per-sample gradient descent on F = (1-gamma) E_D + gamma E_W for a pc_nn network
 * (NARX-R trains it on series-parallel pc_tdl rows).  Per sample, with e = d - y:
 *   dw_jk = -(1-gamma) e x_Hj                               + (2 gamma/N_w) w_jk  (9)
 *   dw_ij = -(1-gamma) (lambda/2) e w_jk (1-x_Hj^2) x_Ii    + (2 gamma/N_w) w_ij  (10)
 *   w <- w - eta dw                                                            (11-12)
 * Both deltas use the weights from before the sample's update (plain back-prop).
 * Biases (thresholds) get the data term only: E_W of eq. (8) sums weights, not
 * thresholds.  N_w counts weights only, N_w = n_hid*n_in + n_hid
 * (pc_nn_nweight), consistent with E_W.
 *
 * What the code computes (details in pc_sgdreg.c): the update as
 * w <- (1 - 2 eta gamma/N_w) w + eta (1-gamma) (data gradient), on the trainer's
 * own copy of the weights in the workspace (input weights of the first
 * 4 floor(n_hid/4) hidden nodes transposed, of the others kept as rows; copied
 * from and back to the pc_nn layout),
 * with the next sample's forward pass fused into the update sweep.  Every
 * forward pass, fused or in the per-epoch RMSE, performs pc_nn_forward's
 * operations in pc_nn_forward's order (four partial sums per dot product, the
 * activation of pc_act.h), so it gives the same bits.  Two code variants, AVX2
 * and baseline x86-64, chosen at run time, give bit-identical results -- in a
 * build without FMA contraction and without fast-math: pc_sgdreg.c sets
 * "#pragma STDC FP_CONTRACT OFF" where the compiler honours it (clang), gets
 * -ffp-contract=off from the Makefile (gcc ignores the pragma), and refuses
 * to compile under -ffast-math (#error). */
#ifndef PC_SGDREG_H
#define PC_SGDREG_H

#include <stddef.h>
#include "pc_nn.h"
#include "pc_rng.h"

/* Training parameters. */
typedef struct {
    double gamma;  /* regularisation ratio of eq. (6), 0 <= gamma <= 1 (0 = no decay) */
    double eta;    /* learning rate of eq. (11-12), > 0 */
    size_t epochs; /* passes over the training rows (paper: 500) */
    int shuffle;   /* 0: samples in time order each epoch; 1: a fresh random order
                      per epoch drawn from the rng passed to pc_sgdreg_train */
    /* Optional observer (NULL: none), called after every epoch with the number
     * of epochs done and the weights in the pc_nn layout (copied out of the
     * trainer's own layout only when it is set): progress output, or scoring
     * checkpoints of one long run (the weights after E epochs are those of an
     * E-epoch run).  A non-zero return stops training and is returned. */
    int (*observe)(void *ctx, size_t epochs_done, const double *w);
    void *observe_ctx;
} pc_sgdreg_param;

/* Defaults: gamma 0.1 (MATLAB msereg's default ratio 0.9 read as 1 - gamma),
 * eta 0.01, 500 epochs, time order, no observer.  eta is not given by the paper: choose it on
 * the training block. */
void pc_sgdreg_param_default(pc_sgdreg_param *p);

/* Scratch for training: the network in the trainer's own layout (see
 * pc_sgdreg.c), net inputs and hidden outputs, and the sample order. */
typedef struct pc_sgdreg_workspace pc_sgdreg_workspace;

/* Workspace for networks of up to n_in inputs and up to n_hid hidden nodes
 * (more fit if they round up to the same multiple of 4) and up to n rows; NULL
 * if out of memory or a size is 0. */
pc_sgdreg_workspace *pc_sgdreg_workspace_alloc(size_t n_in, size_t n_hid, size_t n);

/* Release a workspace; NULL is a no-op. */
void pc_sgdreg_workspace_free(pc_sgdreg_workspace *ws);

/* Train w (pc_nn layout, updated in place) on rows X (n x n_in) with targets d.
 * If rmse_epoch is not NULL, rmse_epoch[e] (e < epochs) receives the training
 * RMSE (eq. 14, one-step-ahead over all n rows in time order) after epoch e; its
 * forward passes are bit for bit those of pc_nn_forward on the same weights.
 * rng is needed only when p->shuffle is set (n-1 draws per epoch, Fisher-Yates
 * from the last position down).  PC_EINVAL on NULL pointers, n = 0, gamma
 * outside [0,1], eta <= 0 or non-finite, a workspace too small, or shuffle
 * without rng; PC_ENUMERIC if the weights become non-finite (checked after
 * every epoch, with or without rmse_epoch; training stops after that epoch,
 * rmse_epoch[e] filled up to it, and w holds the weights reached).  The result
 * is deterministic: the same inputs give the same bits, whichever code variant
 * runs (below). */
int pc_sgdreg_train(const pc_nn *net, double *w, const double *X, const double *d,
                    size_t n, const pc_sgdreg_param *p, pc_rng *rng,
                    pc_sgdreg_workspace *ws, double *rmse_epoch);

/* Code variants of the training loop.  They differ in speed only: both perform
 * the same IEEE operations in the same order and return bit-identical weights
 * and RMSE records.  AUTO (what pc_sgdreg_train uses) picks AVX2 when the CPU
 * has it; forcing a variant is for tests and benchmarks. */
enum {
    PC_SGDREG_AUTO = 0,     /* AVX2 if available, else baseline */
    PC_SGDREG_BASELINE = 1, /* baseline x86-64 (SSE2) or the plain C build elsewhere */
    PC_SGDREG_AVX2 = 2      /* AVX2 (x86-64 with gcc or clang on Linux only) */
};

/* 1 if `variant` can run on this machine, 0 if not or if it is unknown. */
int pc_sgdreg_variant_available(int variant);

/* pc_sgdreg_train with the code variant chosen by the caller; PC_EINVAL also
 * when the variant is unknown or not available here. */
int pc_sgdreg_train_variant(int variant, const pc_nn *net, double *w, const double *X,
                            const double *d, size_t n, const pc_sgdreg_param *p,
                            pc_rng *rng, pc_sgdreg_workspace *ws, double *rmse_epoch);

#endif
