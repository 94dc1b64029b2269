/* pc_cli.h -- the command-line library (build/libpccli.a) that the tools
 * (pcsim, pcfit) and every experiment program link; the numerical library
 * (libpc.a) never exits or prints, this one does.  It gives:
 *   - one-line fatal errors "PROG: message" and exit status 2;
 *   - strict numeric arguments;
 *   - all-or-nothing output files: each file a program writes is created
 *     through pc_cli_create (as a temporary PATH.tmp.XXXXXX of its own, see
 *     pc_out_open) and renamed into place only by pc_cli_finish, so a fatal
 *     error, a write error or SIGINT/SIGTERM/SIGHUP before then leaves
 *     neither the outputs nor their temporaries behind, and two runs writing
 *     one path at once leave one of the two whole files; a signal that was
 *     ignored when the program started (nohup) stays ignored;
 *   - one output per file: a path named twice is refused;
 *   - the one OpenBLAS thread the results are pinned to.
 * The state (program name, the list of pending outputs) lives in pc_cli.c,
 * one per process; nothing here is per-include. */
#ifndef PC_CLI_H
#define PC_CLI_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

/* Set the program name used in messages, pin OpenBLAS to one thread unless
 * OPENBLAS_NUM_THREADS is set (pc_blas_pin_threads), and install the signal
 * handlers that remove pending outputs, for SIGINT, SIGTERM and SIGHUP
 * except those ignored at start (they stay ignored).  Call first in main. */
void pc_cli_init(const char *prog);

/* The name given to pc_cli_init ("pc" before it is called). */
const char *pc_cli_prog(void);

/* Print "PROG: message" (printf format) and a newline on stderr, remove every
 * pending output and exit with status 2. */
void pc_cli_die(const char *fmt, ...) __attribute__((format(printf, 1, 2), noreturn));

/* Parse the argument `s` of `what` as an unsigned decimal integer, or die
 * ("WHAT: 'S' is not a non-negative integer"). */
uint64_t pc_cli_u64(const char *what, const char *s);

/* Parse `s` as a finite decimal number (pc_parse_double), or die
 * ("WHAT: 'S' is not a number"). */
double pc_cli_double(const char *what, const char *s);

/* Die ("PATH: named twice as an output ...") if two of the n output paths
 * (NULL entries skipped; "-" is standard output) name one file: the same
 * string, or the same name in the same folder reached another way.  For a
 * tool to call on its output options before any work. */
void pc_cli_outputs_distinct(const char *const *paths, size_t n);

/* Create the output `path` ("-" or NULL = standard output) as a temporary of
 * its own, to appear under its name at pc_cli_finish; or die, also when a
 * pending output names the same file (pc_cli_outputs_distinct).  Any number
 * of files may be pending at once (each holds an open file until
 * pc_cli_finish). */
FILE *pc_cli_create(const char *path);

/* Flush every pending output and rename each into place; on any write error
 * remove all that are still pending and die.  Afterwards nothing is pending
 * and pc_cli_create may be used again. */
void pc_cli_finish(void);

/* Value of `key` in a "key = number" file (pc_io_kv_get), or die naming the
 * file and the key. */
double pc_cli_kv(const char *path, const char *key);

/* Parse a comma-separated list of seeds ("1,2,3") into seeds[0..max-1]; returns
 * the count, or dies naming `what` on a malformed entry or more than max. */
size_t pc_cli_seed_list(const char *what, const char *list, uint64_t *seeds, size_t max);

/* Expand a path template with one '@' into buf (size n), the '@' replaced by
 * the decimal seed; dies if the template has no '@' or the path is too long. */
void pc_cli_template(const char *tmpl, uint64_t seed, char *buf, size_t n);

/* Format an output path into buf (size n), printf-style; dies if it does not
 * fit ("path too long"), so that a truncated name is never written to. */
void pc_cli_pathf(char *buf, size_t n, const char *fmt, ...) __attribute__((format(printf, 3, 4)));

/* Split a tab-separated line in place (its line end removed) into at most n
 * fields f[0..n-1] and return their count.  A line of more than n fields
 * returns n (the rest is dropped): to see too many, pass an n above the count
 * expected.  For the text tables the experiments write and read. */
size_t pc_cli_split_tabs(char *line, char **f, size_t n);

#endif
