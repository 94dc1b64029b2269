/* pc_cli.h -- the few command-line helpers shared by the tools and the
 * experiment programs (header-only, not part of the library, which never exits):
 * one-line fatal errors prefixed with the program name, strict numeric
 * arguments, and the provenance header of a result file. */
#ifndef PC_CLI_H
#define PC_CLI_H

#include "pc_err.h"
#include "pc_io.h"
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

static const char *pc_cli_prog = "pc";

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

/* Open `path` for atomic writing, or die. */
__attribute__((unused)) static void pc_cli_open(pc_out *o, const char *path)
{
    if (pc_out_open(o, path) != PC_OK) pc_cli_die("%s: cannot open for writing", path);
}

/* Commit an atomic output, or die (the temporary file is removed). */
__attribute__((unused)) static void pc_cli_commit(pc_out *o, const char *path)
{
    if (pc_out_commit(o) != PC_OK) pc_cli_die("%s: write failed", path);
}

/* Value of `key` in a "key = number" file, or die. */
__attribute__((unused)) static double pc_cli_kv(const char *path, const char *key)
{
    char err[512];
    double v;
    if (pc_io_kv_get(path, key, &v, err, sizeof err) != PC_OK) pc_cli_die("%s", err);
    return v;
}

#endif
