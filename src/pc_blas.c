/* pc_blas.c -- OpenBLAS thread control behind pc_blas.h. */
#include "pc_blas.h"
#include <stdlib.h>

/* OpenBLAS extensions (declared here only). */
void openblas_set_num_threads(int n);
int openblas_get_num_threads(void);

void pc_blas_pin_threads(void)
{
    const char *e = getenv("OPENBLAS_NUM_THREADS");
    if (!e || !*e) openblas_set_num_threads(1);
}

int pc_blas_threads(void) { return openblas_get_num_threads(); }
