/* pc_rng.c -- xoshiro256** with splitmix64 seeding (public-domain algorithms by
 * S. Vigna), and the uniform and Gaussian variates built on it. */
#include "pc_rng.h"
#include <math.h>

static uint64_t splitmix64(uint64_t *x)
{
    uint64_t z = (*x += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

void pc_rng_seed(pc_rng *r, uint64_t seed)
{
    uint64_t x = seed;
    for (int i = 0; i < 4; i++) r->s[i] = splitmix64(&x);
    r->have_spare = 0;
    r->spare = 0.0;
}

void pc_rng_seed_stream(pc_rng *r, uint64_t seed, uint64_t stream)
{
    /* Mix the stream index through splitmix64 first so that (seed, stream) pairs
     * that differ in either word give unrelated states. */
    uint64_t x = stream * 0xd1b54a32d192ed03ULL + 0x8bb84b93962eacc9ULL;
    uint64_t salt = splitmix64(&x);
    pc_rng_seed(r, seed ^ salt);
}

uint64_t pc_rng_u64(pc_rng *r)
{
    uint64_t *s = r->s;
    uint64_t result = rotl(s[1] * 5, 7) * 9;
    uint64_t t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl(s[3], 45);
    return result;
}

double pc_rng_uniform(pc_rng *r)
{
    return (double)(pc_rng_u64(r) >> 11) * 0x1.0p-53;
}

double pc_rng_uniform_range(pc_rng *r, double a, double b)
{
    return a + (b - a) * pc_rng_uniform(r);
}

double pc_rng_gauss(pc_rng *r)
{
    if (r->have_spare) {
        r->have_spare = 0;
        return r->spare;
    }
    double x, y, s;
    do {
        x = 2.0 * pc_rng_uniform(r) - 1.0;
        y = 2.0 * pc_rng_uniform(r) - 1.0;
        s = x * x + y * y;
    } while (s >= 1.0 || s == 0.0);
    double f = sqrt(-2.0 * log(s) / s);
    r->spare = y * f;
    r->have_spare = 1;
    return x * f;
}
