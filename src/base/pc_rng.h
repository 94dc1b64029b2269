/* pc_rng.h -- the package's only source of randomness: xoshiro256** (Blackman &
 * Vigna, 2018) seeded through splitmix64, so a seed gives the same stream on every
 * platform and compiler (the C library's generator is never used). */
#ifndef PC_RNG_H
#define PC_RNG_H

#include <stdint.h>

/* Generator state; a plain value, copy it to fork a stream. */
typedef struct {
    uint64_t s[4];        /* xoshiro256** state, never all zero */
    int have_spare;       /* 1 when `spare` holds an unused Gaussian deviate */
    double spare;         /* second deviate of the last polar Box-Muller pair */
} pc_rng;

/* Seed `r` from the 64-bit `seed` via four splitmix64 outputs. */
void pc_rng_seed(pc_rng *r, uint64_t seed);

/* Seed `r` for the independent sub-stream `stream` of the master seed `seed`
 * (for example one stream for the irregularity, one for the force noise, one for
 * weight initialisation), so that changing how many numbers one consumer draws
 * never shifts another consumer's numbers. */
void pc_rng_seed_stream(pc_rng *r, uint64_t seed, uint64_t stream);

/* Next raw 64-bit output of xoshiro256**. */
uint64_t pc_rng_u64(pc_rng *r);

/* Uniform double in [0, 1) with 53 random bits. */
double pc_rng_uniform(pc_rng *r);

/* a + (b - a) u with u = pc_rng_uniform(): uniform on [a, b), except that the
 * rounding of the product and sum can give exactly b (u is below 1, but
 * a + (b - a) u may round up to b when |a| and |b| differ in magnitude). */
double pc_rng_uniform_range(pc_rng *r, double a, double b);

/* Standard normal deviate (Marsaglia polar method; uses only +,*,/,log,sqrt,
 * which IEEE 754 and glibc compute reproducibly). */
double pc_rng_gauss(pc_rng *r);

#endif
