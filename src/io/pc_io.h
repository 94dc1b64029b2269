/* pc_io.h -- text input and output shared by the tools and experiments: strict
 * number parsing, atomic output files (written to a temporary PATH.tmp.XXXXXX
 * of a name of its own, renamed into place only when complete), whitespace-separated tables with '#' comment headers, and
 * the provenance header every generated data file starts with. */
#ifndef PC_IO_H
#define PC_IO_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

/* Parse the whole of `s` as a finite decimal number: an optional sign, digits
 * with an optional decimal point (at least one digit), an optional exponent
 * (e or E, optional sign, digits).  Nothing else: no blanks, no hexadecimal,
 * no inf or nan.  A value below the smallest normal double is accepted as the
 * nearest subnormal (or zero); one beyond the largest double is refused.
 * The decimal point is '.' whatever the program's LC_NUMERIC (pc_locale.h).
 * Returns 0, or PC_EPARSE. */
int pc_parse_double(const char *s, double *out);

/* Parse the whole of `s` as an unsigned decimal integer (no sign).  Returns 0
 * or PC_EPARSE. */
int pc_parse_u64(const char *s, uint64_t *out);

/* An output file being written atomically. */
typedef struct {
    FILE *fp;      /* stream to write to (stdout when no path was given) */
    char *path;    /* final path, or NULL for stdout */
    char *tmp;     /* temporary path PATH.tmp.XXXXXX (mkstemp, in the destination's
                      folder), or NULL for stdout */
} pc_out;

/* Open `path` for atomic writing (NULL or "-" means standard output): a new
 * temporary file (mkstemp) next to it, with the permissions fopen would give
 * (0666 less the umask, which is read by setting it and setting it back: a
 * thread changing the umask at that moment would race with it).
 * Two outputs to one path (in one program or in two at once) each write
 * their own temporary, and the last rename leaves one whole file.  Returns
 * 0, PC_ENOMEM or PC_EIO. */
int pc_out_open(pc_out *o, const char *path);

/* Flush and close; on success rename the temporary file onto the final path.
 * Returns 0, or PC_EIO (a write error) after removing the temporary file. */
int pc_out_commit(pc_out *o);

/* Close and delete the temporary file, leaving no partial output.  Safe to
 * call on a zeroed or already committed pc_out. */
void pc_out_abort(pc_out *o);

/* Write the common provenance lines every generated file starts with:
 *   # program: NAME
 *   # version: V            the package version the program was built from
 *   # commit: C             and its commit (pc_build.h: fixed at link time)
 *   # openblas_version: X   OpenBLAS's version (pc_blas_version)
 *   # openblas_core: K      the core type whose kernels ran (pc_blas_core)
 *   # openblas_threads: T   the number of OpenBLAS threads (the programs use 1)
 * Results are bit-identical for the same OpenBLAS version, core type and T;
 * openblas_threads is always the last line, so a script can copy the block
 * up to it. */
void pc_io_provenance(FILE *fp, const char *program);

/* Write what `NAME --version` prints: "NAME VERSION" on the first line, then
 * "key: value" lines for the commit, the OpenBLAS version, the core type in
 * use, whether OPENBLAS_CORETYPE is set (and to what), the number of OpenBLAS
 * threads and OpenBLAS's configuration string. */
void pc_io_version(FILE *fp, const char *program);

/* Write one LaTeX macro "\newcommand{\NAME}{VALUE}" for the report.  NAME
 * must be letters only (TeX control-word rule); returns PC_EINVAL otherwise
 * and writes nothing. */
int pc_io_macro(FILE *fp, const char *name, const char *value);

/* pc_io_macro with a printf-formatted value (numbers in the C locale). */
int pc_io_macrof(FILE *fp, const char *name, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* Look up `key` in a file of "key = number" lines ('#' starts a comment;
 * blanks around the key and the value are ignored; the first line with the key
 * counts) and store its value in *val (unchanged on failure).  Returns 0,
 * PC_EIO (cannot open or read), PC_EPARSE (the value is not a number, or a
 * line holds a NUL byte), PC_EINVAL (key absent) or PC_ENOMEM, with one line
 * in err. */
int pc_io_kv_get(const char *path, const char *key, double *val, char *err,
                 size_t errlen);

/* pc_io_kv_get on an open stream; `name` stands for the file in messages. */
int pc_io_kv_get_fp(FILE *fp, const char *name, const char *key, double *val, char *err,
                    size_t errlen);

/* One line of a "key = value" file, as pc_io_kv_next splits it. */
typedef struct {
    size_t lineno;    /* the line's number, from 1 (set it to 0 before the first call) */
    size_t nul_at;    /* 0, or the byte (from 1) of the line's first NUL byte; key
                       * and value are then NULL */
    char *key;        /* the text before the first '=', blanks around it removed;
                       * NULL when the line has no '=' */
    char *value;      /* the text after the first '=', blanks around it removed;
                       * NULL when the line has no '=' */
    size_t value_len; /* strlen(value), 0 without one */
} pc_io_kv_line;

/* The next line of a "key = value" file (pc_io_kv_get's and the simulator's
 * parameter files) that is not blank once its '#' comment is cut off, read
 * into *line (*cap bytes, grown as needed; the caller frees *line; kv's
 * strings point into it) and split at its first '=' into *kv.  Blanks are
 * spaces, tabs and line ends.  What a line must hold is the caller's to say
 * (a NUL byte, a missing '=', an empty key, a value that is not a number).
 * Returns 1 with *kv set, 0 at the end of the file, PC_ENOMEM or PC_EIO. */
int pc_io_kv_next(FILE *fp, char **line, size_t *cap, pc_io_kv_line *kv);

/* Read one line of `fp` into *line (getline: *line and *cap grown as needed,
 * the caller frees *line).  Returns 1 and sets *len to the bytes read (line
 * end included; the line may hold NUL bytes, which *len counts); 0 at the end
 * of the file; PC_ENOMEM or PC_EIO when getline fails, which it reports like
 * the end of the file (-1), so that a reader never takes an allocation
 * failure or a read error for a shorter file. */
int pc_io_getline(FILE *fp, char **line, size_t *cap, size_t *len);

/* A printable rendering of the `len` bytes at `s` for a message, into out
 * (n bytes, always terminated): printable ASCII as is, other bytes as \xHH,
 * cut after 40 bytes with "...".  Keeps every message on one line. */
void pc_io_show(char *out, size_t n, const char *s, size_t len);

#endif
