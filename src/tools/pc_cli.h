/* pc_cli.h -- the few command-line helpers shared by the tools and the
 * experiment programs (header-only, not part of the library, which never exits):
 * one-line fatal errors prefixed with the program name, strict numeric
 * arguments, and the provenance header of a result file. */
#ifndef PC_CLI_H
#define PC_CLI_H

#include "pc_err.h"
#include "pc_io.h"
#include "pc_sgdreg.h"
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

static const char *pc_cli_prog = "pc";

/* Every output file a program writes is created through pc_cli_create and
 * appears only when pc_cli_finish renames all of them into place; a fatal error
 * before then removes them all, so a failed run leaves no partial output. */
#define PC_CLI_MAX_OUTPUTS 16
static pc_out pc_cli_outputs[PC_CLI_MAX_OUTPUTS];
static int pc_cli_noutputs;

static void pc_cli_abort_outputs(void)
{
    for (int i = 0; i < pc_cli_noutputs; i++) pc_out_abort(&pc_cli_outputs[i]);
    pc_cli_noutputs = 0;
}

/* OpenBLAS's own API (not in every cblas.h). */
void openblas_set_num_threads(int n);

/* Use one OpenBLAS thread unless OPENBLAS_NUM_THREADS says otherwise: BLAS
 * sums then run in one fixed order, so a seed gives bit-identical results
 * however the program is started (the Makefile exports 1 as well). */
__attribute__((unused)) static void pc_cli_blas_threads(void)
{
    const char *e = getenv("OPENBLAS_NUM_THREADS");
    if (!e || !*e) openblas_set_num_threads(1);
}

/* Print "PROG: message" on stderr and exit with status 2. */
static void pc_cli_die(const char *fmt, ...) __attribute__((format(printf, 1, 2), noreturn));
static void pc_cli_die(const char *fmt, ...)
{
    va_list ap;
    fprintf(stderr, "%s: ", pc_cli_prog);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
    pc_cli_abort_outputs();
    exit(2);
}

/* Parse a seed or count argument named `what`, or die. */
__attribute__((unused)) static uint64_t pc_cli_u64(const char *what, const char *s)
{
    uint64_t v;
    if (pc_parse_u64(s, &v) != PC_OK) pc_cli_die("%s: '%s' is not a non-negative integer", what, s);
    return v;
}

/* Parse a number argument named `what`, or die. */
__attribute__((unused)) static double pc_cli_double(const char *what, const char *s)
{
    double v;
    if (pc_parse_double(s, &v) != PC_OK) pc_cli_die("%s: '%s' is not a number", what, s);
    return v;
}

/* Create the output `path` (written to PATH.tmp until pc_cli_finish), or die. */
__attribute__((unused)) static FILE *pc_cli_create(const char *path)
{
    if (pc_cli_noutputs == PC_CLI_MAX_OUTPUTS) pc_cli_die("more than %d output files", PC_CLI_MAX_OUTPUTS);
    if (pc_out_open(&pc_cli_outputs[pc_cli_noutputs], path) != PC_OK)
        pc_cli_die("%s: cannot open for writing", path);
    return pc_cli_outputs[pc_cli_noutputs++].fp;
}

/* Rename every created output into place, or remove them all and die. */
__attribute__((unused)) static void pc_cli_finish(void)
{
    for (int i = 0; i < pc_cli_noutputs; i++) {
        pc_out *o = &pc_cli_outputs[i];
        const char *path = o->path ? o->path : "standard output";
        if (o->fp && (fflush(o->fp) != 0 || ferror(o->fp))) pc_cli_die("%s: write failed", path);
    }
    for (int i = 0; i < pc_cli_noutputs; i++) {
        char path[1024];
        snprintf(path, sizeof path, "%s", pc_cli_outputs[i].path ? pc_cli_outputs[i].path : "-");
        /* pc_out_commit leaves the entry empty either way; on failure the ones
         * not yet renamed are removed by pc_cli_die. */
        if (pc_out_commit(&pc_cli_outputs[i]) != PC_OK) pc_cli_die("%s: write failed", path);
    }
    pc_cli_noutputs = 0;
}

/* Value of `key` in a "key = number" file, or die. */
__attribute__((unused)) static double pc_cli_kv(const char *path, const char *key)
{
    char err[512];
    double v;
    if (pc_io_kv_get(path, key, &v, err, sizeof err) != PC_OK) pc_cli_die("%s", err);
    return v;
}

/* NARX-R training settings from a select-hyperparameters "chosen" file
 * (narx_gamma, narx_eta, narx_init_a: 0 = Nguyen-Widrow, a > 0 = uniform on
 * [-a, a]), range-checked, with `epochs` epochs in time order; or die naming
 * the file and the key. */
__attribute__((unused)) static void pc_cli_narx_chosen(const char *path, size_t epochs,
                                                       pc_sgdreg_param *sp, double *init_a)
{
    pc_sgdreg_param_default(sp);
    sp->gamma = pc_cli_kv(path, "narx_gamma");
    sp->eta = pc_cli_kv(path, "narx_eta");
    sp->epochs = epochs;
    *init_a = pc_cli_kv(path, "narx_init_a");
    if (!(sp->gamma >= 0 && sp->gamma <= 1)) pc_cli_die("%s: narx_gamma must lie in [0, 1]", path);
    if (!(sp->eta > 0)) pc_cli_die("%s: narx_eta must be positive", path);
    if (!(*init_a >= 0)) pc_cli_die("%s: narx_init_a must not be negative", path);
}

#endif
