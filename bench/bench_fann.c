/* bench_fann.c -- the same per-sample training work done by FANN 2.2 and by
 * pc_sgdreg (eqs. 9-12), in one process on identical data: a 91-17-1 network,
 * symmetric sigmoid (tanh) hidden layer, linear output, incremental (per-sample)
 * back-propagation, 1255 samples x 500 epochs, time order.  Prints the two wall
 * times and their ratio FANN / ours as "bench narx_sgd_speedup_vs_fann R x".
 * Neither run records a per-epoch RMSE here, so the work is the same; each side
 * is timed REPEATS times and the fastest run kept. */
#include "bench_common.h"
#include "pc_nn.h"
#include "pc_sgdreg.h"
#include <doublefann.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>

#define EPOCHS 500
/* Each side is timed this many times, interleaved, and the fastest run kept:
 * on a shared machine the minimum is the least disturbed estimate. */
#define REPEATS 3
#define ETA 0.01 /* learning rate, the same for both */

int main(void)
{
    double *X, *d;
    size_t n = bench_narx_rows(&X, &d, NULL, NULL);
    if (n == 0) { fprintf(stderr, "bench_fann: out of memory\n"); return 1; }
    const size_t ni = 91, nh = 17;

    pc_nn net;
    pc_nn_shape(&net, ni, nh, PC_NN_LAMBDA_TANSIG);
    const size_t P = pc_nn_nparam(&net);
    double *w = malloc(P * sizeof *w), *w0 = malloc(P * sizeof *w0);
    pc_sgdreg_workspace *ws = pc_sgdreg_workspace_alloc(ni, nh, n);
    pc_rng rng;
    pc_rng_seed(&rng, 1);
    if (!w || !w0 || !ws || pc_nn_init_nw(&net, w0, 0.0, 1.0, &rng)) return 1;
    pc_sgdreg_param p = {.gamma = 0.1, .eta = ETA, .epochs = EPOCHS, .shuffle = 0};
    double wall_fann = INFINITY, wall_ours = INFINITY;
    for (int rep = 0; rep < REPEATS; rep++) {
        /* FANN: 91-17-1; steepness 1 makes FANN_SIGMOID_SYMMETRIC exactly tanh
         * (our lambda = 2); no momentum, so one update per sample as eqs. (11)-(12). */
        struct fann *ann = fann_create_standard(3, (unsigned)ni, (unsigned)nh, 1u);
        if (!ann) { fprintf(stderr, "bench_fann: fann_create_standard failed\n"); return 1; }
        fann_set_activation_function_hidden(ann, FANN_SIGMOID_SYMMETRIC);
        fann_set_activation_steepness_hidden(ann, 1.0);
        fann_set_activation_function_output(ann, FANN_LINEAR);
        fann_set_activation_steepness_output(ann, 1.0);
        fann_set_training_algorithm(ann, FANN_TRAIN_INCREMENTAL);
        fann_set_learning_rate(ann, (float)ETA);
        fann_set_learning_momentum(ann, 0.0f);
        fann_randomize_weights(ann, -0.1, 0.1); /* FANN's own libc-rand init: timing only */
        double t = bench_now();
        for (int ep = 0; ep < EPOCHS; ep++)
            for (size_t k = 0; k < n; k++) fann_train(ann, X + k * ni, d + k);
        double tf = bench_now() - t;
        fann_destroy(ann);
        if (tf < wall_fann) wall_fann = tf;

        memcpy(w, w0, P * sizeof *w);
        t = bench_now();
        int rc = pc_sgdreg_train(&net, w, X, d, n, &p, NULL, ws, NULL);
        double to = bench_now() - t;
        if (rc) { fprintf(stderr, "bench_fann: pc_sgdreg_train: %d\n", rc); return 1; }
        if (to < wall_ours) wall_ours = to;
    }

    printf("bench fann_sgd_updates %zu 1\n", n * (size_t)EPOCHS);
    printf("bench fann_sgd_train_wall %.4f s\n", wall_fann);
    printf("bench narx_sgd_train_wall_same_work %.4f s\n", wall_ours);
    printf("bench narx_sgd_speedup_vs_fann %.2f x\n", wall_fann / wall_ours);
    free(w);
    free(w0);
    free(X);
    free(d);
    pc_sgdreg_workspace_free(ws);
    return 0;
}
