/* blascore.c -- print the OpenBLAS version and the core type whose kernels a
 * program started in this environment would use (OpenBLAS's choice for this
 * CPU, or the one OPENBLAS_CORETYPE names), one line.  The Makefile keeps the
 * line in $(B)/openblas-core.txt and remakes libpc.a, and with it every program
 * and result, when it changes: results are bit-identical only for the same
 * OpenBLAS version and core type, and make never mixes two in one results/. */
#include <stdio.h>

char *openblas_get_config(void);
char *openblas_get_corename(void);

int main(void)
{
    printf("%s; core %s\n", openblas_get_config(), openblas_get_corename());
    return 0;
}
