/* pc_size.h -- size arithmetic that cannot overflow, for the allocations of
 * every module: a buffer of a x b elements, or a count a x b + c, is computed
 * only when it fits a size_t.  Header-only (two static inline functions), so
 * that no module keeps a private copy. */
#ifndef PC_SIZE_H
#define PC_SIZE_H

#include <stddef.h>
#include <stdint.h>

/* a * b * c, or 0 if the product overflows a size_t (or is 0). */
static inline size_t pc_size_prod(size_t a, size_t b, size_t c)
{
    if (b && a > SIZE_MAX / b) return 0;
    if (c && a * b > SIZE_MAX / c) return 0;
    return a * b * c;
}

/* a * b + c, or 0 if that overflows a size_t. */
static inline size_t pc_size_muladd(size_t a, size_t b, size_t c)
{
    if (b && a > (SIZE_MAX - c) / b) return 0;
    return a * b + c;
}

#endif
