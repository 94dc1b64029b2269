/* pc_sgdreg.c -- per-sample regularised gradient descent, eqs. (6)-(12) of the
 * paper.  The update is written as w <- decay*w + step, with
 * decay = 1 - eta*2*gamma/N_w and step = eta*(1-gamma)*(data gradient), which is
 * eqs. (11)-(12) rearranged, and the next sample's forward pass is fused into
 * the same sweep over the weights (each weight loaded and stored once a sample).
 *
 * Layout.  At entry the weights are copied from the pc_nn layout into the
 * workspace, and back at exit (also on PC_ENUMERIC).  The first
 * nbw = 4*floor(n_hid/4) hidden nodes are "block" nodes: their input weights
 * are stored transposed, WT[i*nbw + j] = W1[j][i] (n_in x nbw), and swept in
 * blocks of VW = 4 nodes (one AVX2 register), inside a block over the inputs,
 * so that each vector operation does the same thing to 4 weights of one input.
 * The last n_hid mod 4 nodes are "row" nodes, kept as rows of W1 and swept as
 * one vector over the inputs each (for 91-17-1 a padded fifth block for the
 * 17th node would have cost a fifth of the sweep).  b1, w2 and the per-sample
 * vectors (net inputs, hidden outputs) run over n_hid rounded up to 4, the
 * padding lanes zero; they are never copied back.
 *
 * Where the digits come from.  Each hidden node's net input is accumulated in
 * four partial sums over inputs i = 0,4,8..., 1,5,9..., 2,..., 3,... (the tail
 * i >= 4*floor(n_in/4) into the first), combined as ((s0+s1)+(s2+s3)) + b1[j]
 * (block nodes: four vector accumulators; row nodes: the four lanes of one);
 * the output is b2 + w2[0] h[0] + w2[1] h[1] + ... in node order; the activation
 * is pc_act_eval (pc_act.h).  That is exactly the arithmetic of pc_nn_forward, so
 * the trainer's forward passes (the fused one and the per-epoch RMSE pass) give
 * the same bits as pc_nn_forward on the same weights, and the per-epoch RMSE is
 * the one pc_nn_forward would give.  The update of a weight is decay*w + g*x
 * (two products, one sum), the same expression the code had before the layout
 * change.  Nothing is contracted to FMA (-ffp-contract=off) or reassociated, so
 * the vectorised code performs, lane by lane, the roundings of the scalar code.
 *
 * Vectors.  The sweeps are written with GNU C vector types of VW doubles
 * (element-wise IEEE operations); the activation is a plain loop over
 * pc_act_eval for all padded nodes, which -O3 (the Makefile's flag for this
 * file) vectorises in the AVX2 variant and leaves scalar in the baseline one
 * (SSE2 cannot turn a double comparison into the 64-bit mask pc_act.h uses).
 * The per-epoch RMSE pass takes two blocks of nodes per sweep over the inputs
 * and RMSE_ROWS rows per batch; it still adds about half the time of the
 * training without it (a forward pass costs a third of an update in
 * multiplies, and this one needs about 1.5 loads per multiply, broadcast
 * inputs and weights; a row-major variant with fewer loads measured slower,
 * its horizontal sums cost more than it saved).
 *
 * Variants.  The training loop is compiled twice in this file, for AVX2 and for
 * baseline x86-64 (SSE2), from one body (train_body, always inlined into two
 * wrappers with different target attributes), and pc_sgdreg_train picks the
 * AVX2 one when the CPU has it.  Both give bit-identical weights and RMSE
 * records (tests/test_nn.c runs both and compares bit for bit).  The baseline
 * variant sweeps each block as two 2-lane halves (see vec2) and evaluates the
 * activation one node at a time; it is about a quarter slower than the
 * row-major code it replaced was on SSE2. */
#include "pc_sgdreg.h"
#include "pc_act.h"
#include "pc_err.h"

/* The bit-identity of the two variants (and with pc_nn_forward) needs every
 * product and sum rounded on its own: no FMA contraction, no reassociation.
 * clang honours the standard pragma; gcc ignores it (and warns), and gets
 * -ffp-contract=off from the Makefile, which appends it to any CFLAGS.  A
 * fast-math build cannot keep the promise at all. */
#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#endif
#ifdef __FAST_MATH__
#error "pc_sgdreg.c must not be compiled with -ffast-math: its two code variants would no longer give the same bits"
#endif
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* Hidden nodes per vector block: one AVX2 register of doubles (two SSE2
 * registers in the baseline variant). */
#define VW 4

/* Rows per batch of the RMSE pass: the activations and output sums of a batch
 * are independent of each other, so their latencies overlap (one row at a time
 * the pass waited for them on every row). */
#define RMSE_ROWS 4

#if defined(__x86_64__) && defined(__GNUC__) && defined(__gnu_linux__)
#define PC_SGDREG_HAVE_AVX2_VARIANT 1
#else
#define PC_SGDREG_HAVE_AVX2_VARIANT 0
#endif

/* The hot helpers must be inlined into each variant: a helper left out of line
 * would be compiled once, for the baseline, and the AVX2 variant would call it. */
#if defined(__GNUC__)
#define HOT static inline __attribute__((always_inline))
#else
#define HOT static inline
#endif

struct pc_sgdreg_workspace {
    size_t n_in_max;  /* capacity in inputs of WT */
    size_t nhp_max;   /* capacity in (padded) hidden nodes */
    size_t n_max;     /* capacity of order */
    double *WT;       /* n_in x nbw input weights of the block nodes, transposed */
    double *WR;       /* (VW-1) x n_in input weights of the row nodes */
    double *b1, *w2;  /* nhp hidden biases and output weights, padded */
    double *pre;      /* RMSE_ROWS x nhp net inputs of the hidden nodes */
    double *hid;      /* RMSE_ROWS x nhp hidden outputs x_H (row 0: the sample's) */
    size_t *order;    /* sample order of the current epoch */
};

static size_t pad_hid(size_t nh) { return (nh + VW - 1) / VW * VW; }

void pc_sgdreg_param_default(pc_sgdreg_param *p)
{
    p->gamma = 0.1;
    p->eta = 0.01;
    p->epochs = 500;
    p->observe = NULL;
    p->observe_ctx = NULL;
    p->shuffle = 0;
}

/* malloc for vector data: 64-byte aligned (a cache line), size rounded up as
 * aligned_alloc requires. */
static double *alloc_vec(size_t count)
{
    size_t bytes = (count * sizeof(double) + 63) / 64 * 64;
    return aligned_alloc(64, bytes);
}

pc_sgdreg_workspace *pc_sgdreg_workspace_alloc(size_t n_in, size_t n_hid, size_t n)
{
    if (n_in == 0 || n_hid == 0 || n == 0 || n_hid > SIZE_MAX / sizeof(double) / RMSE_ROWS)
        return NULL;
    const size_t nhp = pad_hid(n_hid);
    if (n_in > SIZE_MAX / sizeof(double) / nhp || n > SIZE_MAX / sizeof(size_t))
        return NULL;
    pc_sgdreg_workspace *ws = calloc(1, sizeof *ws);
    if (!ws) return NULL;
    ws->WT = alloc_vec(n_in * nhp);
    ws->WR = alloc_vec(n_in * (VW - 1));
    ws->b1 = alloc_vec(nhp);
    ws->w2 = alloc_vec(nhp);
    ws->pre = alloc_vec(RMSE_ROWS * nhp);
    ws->hid = alloc_vec(RMSE_ROWS * nhp);
    ws->order = malloc(n * sizeof *ws->order);
    if (!ws->WT || !ws->WR || !ws->b1 || !ws->w2 || !ws->pre || !ws->hid ||
        !ws->order) {
        pc_sgdreg_workspace_free(ws);
        return NULL;
    }
    ws->n_in_max = n_in;
    ws->nhp_max = nhp;
    ws->n_max = n;
    return ws;
}

void pc_sgdreg_workspace_free(pc_sgdreg_workspace *ws)
{
    if (!ws) return;
    free(ws->WT);
    free(ws->WR);
    free(ws->b1);
    free(ws->w2);
    free(ws->pre);
    free(ws->hid);
    free(ws->order);
    free(ws);
}

/* The trainer's state.  The first nbw = VW*floor(n_hid/VW) hidden nodes are
 * "block" nodes, their input weights transposed in WT (n_in x nbw); the last
 * nr = n_hid - nbw < VW are "row" nodes, their weights kept as rows in WR
 * (nr x n_in), each swept as one vector over the inputs: a padded block for one
 * to three nodes would cost as much as a full one (for 91-17-1 the 17th node
 * alone would take a fifth of the work).  b1, w2 and the per-sample vectors
 * run over nhp = n_hid rounded up to VW, the lanes past n_hid zero. */
typedef struct {
    size_t ni, nh, nhp, nbw, nr;
    int narrow; /* 1 in the baseline variant: blocks swept as two halves (below) */
    double lambda;
    double *restrict WT, *restrict WR, *restrict b1, *restrict w2;
    double b2;
} net_t;

/* pc_nn layout -> trainer layout (padding lanes zero). */
static void to_internal(net_t *t, const double *w)
{
    const size_t ni = t->ni, nh = t->nh, nhp = t->nhp, nbw = t->nbw;
    for (size_t i = 0; i < ni; i++)
        for (size_t j = 0; j < nbw; j++) t->WT[i * nbw + j] = w[j * ni + i];
    memcpy(t->WR, w + nbw * ni, t->nr * ni * sizeof *w);
    for (size_t j = 0; j < nhp; j++) {
        t->b1[j] = j < nh ? w[nh * ni + j] : 0.0;
        t->w2[j] = j < nh ? w[nh * ni + nh + j] : 0.0;
    }
    t->b2 = w[nh * ni + 2 * nh];
}

/* Trainer layout -> pc_nn layout. */
static void to_external(const net_t *t, double *w)
{
    const size_t ni = t->ni, nh = t->nh, nbw = t->nbw;
    for (size_t j = 0; j < nbw; j++)
        for (size_t i = 0; i < ni; i++) w[j * ni + i] = t->WT[i * nbw + j];
    memcpy(w + nbw * ni, t->WR, t->nr * ni * sizeof *w);
    for (size_t j = 0; j < nh; j++) {
        w[nh * ni + j] = t->b1[j];
        w[nh * ni + nh + j] = t->w2[j];
    }
    w[nh * ni + 2 * nh] = t->b2;
}

/* hid[j] = f(pre[j]) for all nhp lanes: a plain loop over pc_act_eval, which
 * has no call and no branch, so gcc vectorises it. */
HOT void act_all(size_t nhp, double lambda, const double *restrict pre,
                           double *restrict hid)
{
    for (size_t j = 0; j < nhp; j++) hid[j] = pc_act_eval(lambda, pre[j]);
}

/* Output b2 + sum_j w2[j] hid[j] in node order (as pc_nn_forward). */
HOT double output(const net_t *t, const double *restrict hid)
{
    double y = t->b2;
    for (size_t j = 0; j < t->nh; j++) y += t->w2[j] * hid[j];
    return y;
}

/* VW doubles, the lanes of one block of hidden nodes (GNU C vector extension:
 * element-wise IEEE operations, one AVX2 register or two SSE2 registers).
 * Declared with the alignment of a double, so a load or store may sit anywhere
 * (WT rows are 32-byte aligned anyway: WT is 64-byte aligned, nhp a multiple of
 * VW); may_alias, because it reads and writes double arrays. */
typedef double vec __attribute__((vector_size(VW * sizeof(double)), aligned(sizeof(double)),
                                  may_alias));

/* The VW-vector at p, and p's VW-vector receiving v. */
#define VLOAD(p) (*(const vec *)(const void *)(p))
#define VSTORE(p, v) (*(vec *)(void *)(p) = (v))
/* Scalar broadcast to all lanes (exact: no arithmetic). */
#define VDUP(s) ((vec){(s), (s), (s), (s)})

/* Half a block, one SSE2 register.  The baseline variant sweeps each block as
 * two halves: with whole 4-lane vectors (two SSE2 registers each) the four
 * partial sums, the factors and the temporaries do not fit the 16 registers
 * and spill; lane by lane the operations are the same, so are the bits. */
typedef double vec2 __attribute__((vector_size(2 * sizeof(double)), aligned(sizeof(double)),
                                   may_alias));
#define VLOAD2(p) (*(const vec2 *)(const void *)(p))
#define VSTORE2(p, v) (*(vec2 *)(void *)(p) = (v))
#define VDUP2(s) ((vec2){(s), (s)})

/* The two kernels of the sweeps over a block's input weights, written once
 * and instantiated below for each width of lanes V (vec2: half a block, the
 * baseline variant; vec: one block) and each count K of such groups of lanes
 * side by side (K = 2 in the AVX2 variant's net-input pass: each input's
 * broadcast then serves eight nodes, and the eight partial sums are
 * independent, which hides the add latency; a single 8-lane vector type,
 * which gcc splits for AVX2, measured half as fast).  Both accumulate the net
 * input of each lane in the four partial sums of pc_nn_forward (inputs
 * i = 0,4,8.., 1,5,9.., 2,.., 3,..; the tail into the first), combined as
 * ((s0 + s1) + (s2 + s3)) + b1 (see the top): every width and count gives the
 * same bits, lane by lane.
 *
 * NET_INPUT: net inputs p[jb..] of the K groups' nodes for one row x. */
#define DEFINE_NET_INPUT(NAME, V, LD, ST, DUP, K)                                        \
    HOT void NAME(const net_t *t, const double *restrict x, double *restrict p, size_t jb) \
    {                                                                                    \
        const size_t ni = t->ni, nbw = t->nbw; /* the row stride of WT */                \
        const size_t w = sizeof(V) / sizeof(double);                                     \
        const double *col = t->WT + jb;                                                  \
        V a0[K], a1[K], a2[K], a3[K];                                                    \
        for (int q = 0; q < (K); q++) a0[q] = a1[q] = a2[q] = a3[q] = DUP(0.0);          \
        size_t i = 0;                                                                    \
        for (; i + 4 <= ni; i += 4) {                                                    \
            const double *r = col + i * nbw;                                             \
            const V x0 = DUP(x[i]), x1 = DUP(x[i + 1]), x2 = DUP(x[i + 2]), x3 = DUP(x[i + 3]); \
            for (int q = 0; q < (K); q++) {                                              \
                a0[q] += LD(r + q * w) * x0;                                             \
                a1[q] += LD(r + nbw + q * w) * x1;                                       \
                a2[q] += LD(r + 2 * nbw + q * w) * x2;                                   \
                a3[q] += LD(r + 3 * nbw + q * w) * x3;                                   \
            }                                                                            \
        }                                                                                \
        for (; i < ni; i++) {                                                            \
            const V x0 = DUP(x[i]);                                                      \
            for (int q = 0; q < (K); q++) a0[q] += LD(col + i * nbw + q * w) * x0;       \
        }                                                                                \
        for (int q = 0; q < (K); q++)                                                    \
            ST(p + jb + q * w, ((a0[q] + a1[q]) + (a2[q] + a3[q])) + LD(t->b1 + jb + q * w)); \
    }

/* SWEEP: the update W1 <- decay W1 + g x of the lanes' input weights (gb their
 * gradient factors) and, if xn is not NULL, the next row's net inputs through
 * the updated weights, into pre[jb..], in the same sweep. */
#define DEFINE_SWEEP(NAME, V, LD, ST, DUP)                                               \
    HOT void NAME(net_t *t, const double *restrict x, const double *restrict xn,        \
                  double decay, V gb, double *restrict pre, size_t jb)                   \
    {                                                                                    \
        const size_t ni = t->ni, nbw = t->nbw;                                           \
        double *col = t->WT + jb;                                                        \
        const V dv = DUP(decay);                                                         \
        if (!xn) {                                                                       \
            for (size_t i = 0; i < ni; i++)                                              \
                ST(col + i * nbw, dv * LD(col + i * nbw) + gb * DUP(x[i]));               \
            return;                                                                      \
        }                                                                                \
        V a0 = DUP(0.0), a1 = a0, a2 = a0, a3 = a0;                                      \
        size_t i = 0;                                                                    \
        for (; i + 4 <= ni; i += 4) {                                                    \
            double *r = col + i * nbw;                                                   \
            const V v0 = dv * LD(r) + gb * DUP(x[i]);                                    \
            const V v1 = dv * LD(r + nbw) + gb * DUP(x[i + 1]);                          \
            const V v2 = dv * LD(r + 2 * nbw) + gb * DUP(x[i + 2]);                      \
            const V v3 = dv * LD(r + 3 * nbw) + gb * DUP(x[i + 3]);                      \
            ST(r, v0);                                                                   \
            ST(r + nbw, v1);                                                             \
            ST(r + 2 * nbw, v2);                                                         \
            ST(r + 3 * nbw, v3);                                                         \
            a0 += v0 * DUP(xn[i]);                                                       \
            a1 += v1 * DUP(xn[i + 1]);                                                   \
            a2 += v2 * DUP(xn[i + 2]);                                                   \
            a3 += v3 * DUP(xn[i + 3]);                                                   \
        }                                                                                \
        for (; i < ni; i++) {                                                            \
            const V v0 = dv * LD(col + i * nbw) + gb * DUP(x[i]);                        \
            ST(col + i * nbw, v0);                                                       \
            a0 += v0 * DUP(xn[i]);                                                       \
        }                                                                                \
        ST(pre + jb, ((a0 + a1) + (a2 + a3)) + LD(t->b1 + jb));                          \
    }

DEFINE_NET_INPUT(net_input_half, vec2, VLOAD2, VSTORE2, VDUP2, 1)
DEFINE_NET_INPUT(net_input_block, vec, VLOAD, VSTORE, VDUP, 1)
DEFINE_NET_INPUT(net_input_two_blocks, vec, VLOAD, VSTORE, VDUP, 2)
DEFINE_SWEEP(sweep_half, vec2, VLOAD2, VSTORE2, VDUP2)
DEFINE_SWEEP(sweep_block, vec, VLOAD, VSTORE, VDUP)

/* Net input of row node j (weights wr[0..n_in-1]) for row x: one vector over
 * the inputs, whose lane l accumulates the inputs i = l mod 4 -- the four
 * partial sums of pc_nn_forward, the tail i >= 4 floor(n_in/4) into lane 0. */
HOT double net_input_row(const net_t *t, const double *restrict wr, const double *restrict x,
                         size_t j)
{
    const size_t ni = t->ni;
    vec a = VDUP(0.0);
    size_t i = 0;
    for (; i + 4 <= ni; i += 4) a += VLOAD(wr + i) * VLOAD(x + i);
    double s0 = a[0];
    for (; i < ni; i++) s0 += wr[i] * x[i];
    return ((s0 + a[1]) + (a[2] + a[3])) + t->b1[j];
}

/* Net inputs of all hidden nodes for one row x: block nodes two blocks at a
 * time (each input's broadcast then serves eight nodes, and the eight partial
 * sums are independent, which hides the add latency), then the row nodes; the
 * arithmetic per node is that of pc_nn_forward's four-partial-sum dot product
 * (see the top).  Padding lanes get 0. */
HOT void net_input_pairs(const net_t *t, const double *restrict x, double *restrict p)
{
    const size_t ni = t->ni, nhp = t->nbw;
    size_t jb = 0;
    if (t->narrow) {
        for (; jb < nhp; jb += VW / 2) net_input_half(t, x, p, jb);
    }
    for (; jb + 2 * VW <= nhp; jb += 2 * VW) net_input_two_blocks(t, x, p, jb);
    if (jb < nhp) net_input_block(t, x, p, jb);
    for (size_t r = 0; r < t->nr; r++) p[nhp + r] = net_input_row(t, t->WR + r * ni, x, nhp + r);
    for (size_t j = nhp + t->nr; j < t->nhp; j++) p[j] = 0.0; /* padding lanes */
}

/* Training RMSE (eq. 14) over all n rows in time order, errors summed in row
 * order; pre and hid hold RMSE_ROWS rows of nhp. */
HOT double rmse_pass(const net_t *t, const double *X, const double *d, size_t n,
                     double *restrict pre, double *restrict hid)
{
    const size_t nhp = t->nhp;
    double s2 = 0.0;
    for (size_t k = 0; k < n; k += RMSE_ROWS) {
        const size_t m = n - k < RMSE_ROWS ? n - k : RMSE_ROWS;
        for (size_t q = 0; q < m; q++) net_input_pairs(t, X + (k + q) * t->ni, pre + q * nhp);
        act_all(m * nhp, t->lambda, pre, hid);
        double e[RMSE_ROWS];
        for (size_t q = 0; q < m; q++) e[q] = d[k + q] - output(t, hid + q * nhp);
        for (size_t q = 0; q < m; q++) s2 += e[q] * e[q];
    }
    return sqrt(s2 / (double)n);
}

/* One sample of eqs. (9)-(12) for row x with target d, given its forward pass
 * (output y, hidden outputs hid).  Block by block of VW hidden nodes:
 * g_j = eta (1-gamma) e (lambda/2) w2[j] (1 - h_j^2) with the old w2 (both deltas
 * use the weights from before the update), b1 += g, w2 <- decay w2 + c h, and
 * W1 <- decay W1 + g x over all inputs; b2 += c.  If xn is not NULL the next
 * row's net inputs through the *updated* weights are accumulated in the same
 * sweep (into pre), hid receives the next row's hidden outputs and the return
 * value is its output: the arithmetic of net_input_block, act_all and output.  The
 * activations of all blocks run together after the sweep (independent vectors,
 * so their latency overlaps; one block's at a time measured 25 % slower). */
HOT double update(net_t *t, const double *restrict x, double d, double y,
                  double *restrict hid, double *restrict pre, const double *restrict xn,
                  double c_data, double decay)
{
    const size_t ni = t->ni, nhp = t->nhp, nbw = t->nbw;
    double *restrict b1 = t->b1, *restrict w2 = t->w2;
    const double c = c_data * (d - y); /* eta (1-gamma) (d - y) */
    const double c_half_l = c * (0.5 * t->lambda);
    const vec dv = VDUP(decay), cv = VDUP(c), chv = VDUP(c_half_l), one = VDUP(1.0);
    t->b2 += c;
    /* the row nodes first: each is one chain of vector sums, whose latency the
     * block sweeps below then cover */
    if (nbw < nhp) {
        const vec h = VLOAD(hid + nbw), w2o = VLOAD(w2 + nbw);
        const vec gt = chv * w2o * (one - h * h);
        VSTORE(b1 + nbw, VLOAD(b1 + nbw) + gt);
        VSTORE(w2 + nbw, dv * w2o + cv * h);
        for (size_t r = 0; r < t->nr; r++) {
            double *restrict wr = t->WR + r * ni;
            const double g = gt[r];
            const vec gv = VDUP(g);
            vec a = VDUP(0.0);
            size_t i = 0;
            if (!xn) {
                for (; i + 4 <= ni; i += 4) VSTORE(wr + i, dv * VLOAD(wr + i) + gv * VLOAD(x + i));
                for (; i < ni; i++) wr[i] = decay * wr[i] + g * x[i];
                continue;
            }
            for (; i + 4 <= ni; i += 4) {
                const vec v = dv * VLOAD(wr + i) + gv * VLOAD(x + i);
                VSTORE(wr + i, v);
                a += v * VLOAD(xn + i);
            }
            double s0 = a[0];
            for (; i < ni; i++) {
                const double v = decay * wr[i] + g * x[i];
                wr[i] = v;
                s0 += v * xn[i];
            }
            pre[nbw + r] = ((s0 + a[1]) + (a[2] + a[3])) + b1[nbw + r];
        }
        for (size_t j = nbw + t->nr; j < nhp; j++) pre[j] = 0.0; /* padding lanes */
    }
    for (size_t jb = 0; jb < nbw; jb += VW) {
        const vec h = VLOAD(hid + jb), w2o = VLOAD(w2 + jb);
        const vec gb = chv * w2o * (one - h * h); /* uses the old w_jk */
        VSTORE(b1 + jb, VLOAD(b1 + jb) + gb);
        VSTORE(w2 + jb, dv * w2o + cv * h);
        if (t->narrow) {
            double g[VW];
            VSTORE(g, gb);
            sweep_half(t, x, xn, decay, VLOAD2(g), pre, jb);
            sweep_half(t, x, xn, decay, VLOAD2(g + VW / 2), pre, jb + VW / 2);
        } else {
            sweep_block(t, x, xn, decay, gb, pre, jb);
        }
    }
    if (!xn) return 0.0;
    act_all(nhp, t->lambda, pre, hid);
    return output(t, hid);
}

/* 1 if every weight and threshold of the trainer's copy is finite (1.6e3
 * values for 91-17-1: a few microseconds an epoch, against milliseconds). */
HOT int finite_net(const net_t *t)
{
    int ok = isfinite(t->b2);
    for (size_t k = 0; k < t->ni * t->nbw; k++) ok &= isfinite(t->WT[k]) != 0;
    for (size_t k = 0; k < t->nr * t->ni; k++) ok &= isfinite(t->WR[k]) != 0;
    for (size_t j = 0; j < t->nh; j++) ok &= isfinite(t->b1[j]) && isfinite(t->w2[j]);
    return ok;
}

/* The whole training, eqs. (9)-(12) over the epochs; inlined into each variant
 * below so that each is compiled for its own instruction set. */
HOT int
train_body(const pc_nn *net, double *w, const double *X, const double *d, size_t n,
           const pc_sgdreg_param *p, pc_rng *rng, pc_sgdreg_workspace *ws,
           double *rmse_epoch, int narrow)
{
    const size_t nbw = net->n_hid / VW * VW;
    net_t t = {net->n_in, net->n_hid, pad_hid(net->n_hid), nbw, net->n_hid - nbw, narrow,
               net->lambda, ws->WT, ws->WR, ws->b1, ws->w2, 0.0};
    const size_t ni = t.ni;
    const double n_w = (double)pc_nn_nweight(net);
    const double decay = 1.0 - p->eta * 2.0 * p->gamma / n_w;
    const double c_data = p->eta * (1.0 - p->gamma);
    size_t *order = ws->order;
    int rc = PC_OK;
    to_internal(&t, w);
    for (size_t k = 0; k < n; k++) order[k] = k;
    for (size_t ep = 0; ep < p->epochs; ep++) {
        if (p->shuffle) { /* Fisher-Yates from the caller's stream */
            for (size_t k = n - 1; k > 0; k--) {
                size_t m = (size_t)(pc_rng_uniform(rng) * (double)(k + 1));
                size_t tmp = order[k];
                order[k] = order[m];
                order[m] = tmp;
            }
        }
        net_input_pairs(&t, X + order[0] * ni, ws->pre);
        act_all(t.nhp, t.lambda, ws->pre, ws->hid);
        double y = output(&t, ws->hid);
        for (size_t k = 0; k < n; k++) {
            const size_t s = order[k];
            const double *xn = k + 1 < n ? X + order[k + 1] * ni : NULL;
            y = update(&t, X + s * ni, d[s], y, ws->hid, ws->pre, xn, c_data, decay);
        }
        if (rmse_epoch) {
            rmse_epoch[ep] = rmse_pass(&t, X, d, n, ws->pre, ws->hid);
            if (!isfinite(rmse_epoch[ep])) {
                rc = PC_ENUMERIC;
                break;
            }
        }
        if (!finite_net(&t)) { /* with or without the RMSE record: stop here */
            rc = PC_ENUMERIC;
            break;
        }
        if (p->observe) { /* the weights in the pc_nn layout, then go on */
            to_external(&t, w);
            if ((rc = p->observe(p->observe_ctx, ep + 1, w)) != 0) break;
        }
    }
    to_external(&t, w);
    if (rc) return rc;
    const size_t P = pc_nn_nparam(net);
    for (size_t q = 0; q < P; q++)
        if (!isfinite(w[q])) return PC_ENUMERIC;
    return PC_OK;
}

static int train_baseline(const pc_nn *net, double *w, const double *X, const double *d,
                          size_t n, const pc_sgdreg_param *p, pc_rng *rng,
                          pc_sgdreg_workspace *ws, double *rmse_epoch)
{
    return train_body(net, w, X, d, n, p, rng, ws, rmse_epoch, 1);
}

#if PC_SGDREG_HAVE_AVX2_VARIANT
/* Clear the upper halves of the vector registers before the baseline variant
 * runs on a CPU with AVX: legacy SSE instructions keep those halves, so with
 * them dirty (after AVX code anywhere in the process) every SSE operation waits
 * for the previous value of its register; measured 3.5 times slower. */
__attribute__((target("avx"))) static void clear_upper(void) { __builtin_ia32_vzeroupper(); }

__attribute__((target("avx2"))) static int
train_avx2(const pc_nn *net, double *w, const double *X, const double *d, size_t n,
           const pc_sgdreg_param *p, pc_rng *rng, pc_sgdreg_workspace *ws,
           double *rmse_epoch)
{
    return train_body(net, w, X, d, n, p, rng, ws, rmse_epoch, 0);
}
#endif

int pc_sgdreg_variant_available(int variant)
{
    switch (variant) {
    case PC_SGDREG_AUTO:
    case PC_SGDREG_BASELINE:
        return 1;
    case PC_SGDREG_AVX2:
#if PC_SGDREG_HAVE_AVX2_VARIANT
        __builtin_cpu_init();
        return __builtin_cpu_supports("avx2") ? 1 : 0;
#else
        return 0;
#endif
    default:
        return 0;
    }
}

int pc_sgdreg_train_variant(int variant, const pc_nn *net, double *w, const double *X,
                            const double *d, size_t n, const pc_sgdreg_param *p,
                            pc_rng *rng, pc_sgdreg_workspace *ws, double *rmse_epoch)
{
    if (!pc_sgdreg_variant_available(variant)) return PC_EINVAL;
    if (!net || !w || !X || !d || !p || !ws || n == 0) return PC_EINVAL;
    if (!(p->gamma >= 0.0 && p->gamma <= 1.0)) return PC_EINVAL;
    if (!isfinite(p->eta) || !(p->eta > 0.0)) return PC_EINVAL;
    if (p->shuffle && !rng) return PC_EINVAL;
    if (ws->n_in_max < net->n_in || ws->nhp_max < pad_hid(net->n_hid) || ws->n_max < n)
        return PC_EINVAL;
#if PC_SGDREG_HAVE_AVX2_VARIANT
    if (variant == PC_SGDREG_AVX2 ||
        (variant == PC_SGDREG_AUTO && pc_sgdreg_variant_available(PC_SGDREG_AVX2)))
        return train_avx2(net, w, X, d, n, p, rng, ws, rmse_epoch);
    if (__builtin_cpu_supports("avx")) clear_upper();
#endif
    return train_baseline(net, w, X, d, n, p, rng, ws, rmse_epoch);
}

int pc_sgdreg_train(const pc_nn *net, double *w, const double *X, const double *d,
                    size_t n, const pc_sgdreg_param *p, pc_rng *rng,
                    pc_sgdreg_workspace *ws, double *rmse_epoch)
{
    return pc_sgdreg_train_variant(PC_SGDREG_AUTO, net, w, X, d, n, p, rng, ws, rmse_epoch);
}
