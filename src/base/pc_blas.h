/* pc_blas.h -- the one place the package touches OpenBLAS's own extensions
 * (thread control and what OpenBLAS says about itself, not in every cblas.h).
 *
 * Results are bit-identical for a given OpenBLAS version, core type (the
 * kernels OpenBLAS picks for the CPU at run time, or those the environment
 * variable OPENBLAS_CORETYPE names) and number of BLAS threads; the
 * package's programs use one thread, and every result file records all three
 * (pc_io_provenance). */
#ifndef PC_BLAS_H
#define PC_BLAS_H

#include <stddef.h>

/* Use one OpenBLAS thread unless the environment variable
 * OPENBLAS_NUM_THREADS is set (then OpenBLAS's own choice stands), so that
 * BLAS sums run in one fixed order however a program is started. */
void pc_blas_pin_threads(void);

/* The number of OpenBLAS threads in force (recorded in every result file). */
int pc_blas_threads(void);

/* The core type whose kernels are in use ("Haswell", "SkylakeX", "Prescott",
 * ...), as openblas_get_corename() gives it: OpenBLAS's choice for this CPU,
 * or the one OPENBLAS_CORETYPE names when this CPU supports it. */
const char *pc_blas_core(void);

/* OpenBLAS's build configuration, openblas_get_config(), e.g. "OpenBLAS
 * 0.3.21 NO_LAPACKE DYNAMIC_ARCH NO_AFFINITY Haswell MAX_THREADS=64". */
const char *pc_blas_config(void);

/* The OpenBLAS version alone ("0.3.21": the configuration's second word, or
 * "unknown" when it does not start with "OpenBLAS ") into buf (n bytes,
 * always terminated when n > 0). */
void pc_blas_version(char *buf, size_t n);

#endif
