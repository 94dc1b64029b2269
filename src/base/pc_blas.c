/* pc_blas.c -- OpenBLAS thread control and self-description behind pc_blas.h. */
#include "pc_blas.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* OpenBLAS extensions (declared here only). */
void openblas_set_num_threads(int n);
int openblas_get_num_threads(void);
char *openblas_get_config(void);
char *openblas_get_corename(void);

void pc_blas_pin_threads(void)
{
    const char *e = getenv("OPENBLAS_NUM_THREADS");
    if (!e || !*e) openblas_set_num_threads(1);
}

int pc_blas_threads(void) { return openblas_get_num_threads(); }

const char *pc_blas_core(void)
{
    const char *c = openblas_get_corename();
    return c && *c ? c : "unknown";
}

const char *pc_blas_config(void)
{
    const char *c = openblas_get_config();
    return c && *c ? c : "unknown";
}

void pc_blas_version(char *buf, size_t n)
{
    if (n == 0) return;
    const char *c = pc_blas_config(), *pre = "OpenBLAS ";
    size_t k = strlen(pre);
    if (strncmp(c, pre, k) != 0 || c[k] == '\0' || c[k] == ' ') {
        snprintf(buf, n, "unknown");
        return;
    }
    snprintf(buf, n, "%.*s", (int)strcspn(c + k, " "), c + k);
}
