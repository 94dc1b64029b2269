/* pc_model.h -- a trained model saved as text and read back bit-exactly, so a
 * model fitted once (pcfit -m) can be applied to new records (pcfit predict).
 *
 * File format, version 1 (every line ends in LF; fields separated by one space):
 *
 *   # ...                        any number of '#' comment lines: the provenance
 *                                header (program, commit, OpenBLAS threads, what
 *                                the model was trained on); only before `pcmodel`
 *   pcmodel 1                    magic word and format version
 *   kind K                       narx | arx | bp | elman | poly
 *   input_delays A B             input taps u(t-A) .. u(t-B) (pc_tdl in_first,
 *                                in_last; A > 0 is a dead time; elman: 0 0)
 *   feedback_delays Q            output taps y(t-1) .. y(t-Q) (bp, elman: 0)
 *   hidden H                     hidden nodes (arx: 0)
 *   lambda L                     activation steepness of eq. (5) (arx: 0)
 *   first_target F               1-based first target sample of each record
 *                                (F - 1 >= the largest delay)
 *   zero_input Z                 1 if the input was replaced by zeros after
 *                                scaling (a control without u), else 0
 *   input_column NAME            the column the model was trained on (rest of
 *   output_column NAME           the line, 1..255 printable characters)
 *   input_scale MIN MAX          min-max scaling of eq. (13) of the input and
 *   output_scale MIN MAX         of the output, in their own units, MIN < MAX
 *   terms T                      poly only: T lines "A B C", the
 *                                factors of each term (pc_poly_term: 1-based
 *                                regressor columns, non-increasing, 0 unused)
 *   parameters P                 number of parameters, then P lines of one
 *                                number each, in the layout of the kind's module:
 *                                pc_nn.h (narx, bp), pc_elman.h (elman),
 *                                pc_narx_predictor_arx (arx: taps, intercept),
 *                                pc_poly.h (poly: one coefficient per term)
 *   checksum CRC LEN             POSIX cksum (CRC-32 and length) of every byte
 *                                before this line: the output of
 *                                `head -n -1 FILE | cksum`
 *
 * Every number is written with %.17g in the C locale (a '.' whatever the
 * program's LC_NUMERIC), which a correctly rounded reader (strtod) turns back
 * into the same double; numbers are read as finite decimals
 * (pc_parse_double), counts as unsigned decimals.  The reader is strict: the
 * keys in this order, each once; anything else, a NUL byte, a missing final
 * newline, a version other than 1, a checksum that does not match, sizes that
 * do not fit each other, or any line after the checksum is refused with one
 * line "PATH: [line N: ]reason", never a crash (a fuzz harness's contract).
 * The kind poly and its terms section were added to format 1 without a new
 * version: files of the other kinds are unchanged, byte for byte, and a
 * reader without poly refuses a poly file by its kind. */
#ifndef PC_MODEL_H
#define PC_MODEL_H

#include <stddef.h>
#include <stdio.h>
#include "pc_data.h"
#include "pc_poly.h"
#include "pc_tdl.h"

/* The format version this module writes and reads. */
#define PC_MODEL_VERSION 1

/* Model kinds. */
enum {
    PC_MODEL_NARX = 1,  /* pc_nn on the regressor of tdl (input and feedback taps) */
    PC_MODEL_ARX = 2,   /* linear ARX on the regressor of tdl, intercept last */
    PC_MODEL_BP = 3,    /* pc_nn on an input window (feedback_delays 0) */
    PC_MODEL_ELMAN = 4, /* pc_elman: input u(t) only */
    PC_MODEL_POLY = 5   /* polynomial NARX on the regressor of tdl (pc_poly.h) */
};

/* Longest column name kept (bytes, without the terminating NUL). */
#define PC_MODEL_NAME_MAX 255

/* A model: its shape, its data conventions and its parameters. */
typedef struct {
    int kind;                 /* PC_MODEL_* */
    pc_tdl tdl;               /* taps (elman: 0, 0, 0) */
    size_t n_hid;             /* hidden nodes (arx: 0) */
    double lambda;            /* activation steepness (arx: 0) */
    size_t first_target;      /* 0-based first target of every record */
    int zero_input;           /* 1: the input is replaced by zeros after scaling */
    char input_column[PC_MODEL_NAME_MAX + 1];  /* column spec used in training */
    char output_column[PC_MODEL_NAME_MAX + 1];
    pc_minmax su, sy;         /* scaling of input and output, in their units */
    size_t n_param;           /* number of parameters */
    double *w;                /* n_param parameters (owned: pc_model_free) */
    size_t n_terms;           /* poly: number of terms (= n_param); else 0 */
    pc_poly_term *terms;      /* poly: the terms (owned: pc_model_free); else NULL */
} pc_model;

/* Name of a kind ("narx", ...), or NULL for an unknown one. */
const char *pc_model_kind_name(int kind);

/* Number of parameters a kind has for a shape, or 0 if the shape is invalid
 * for the kind or the count overflows (poly: 0, its count is its number of
 * terms). */
size_t pc_model_nparam(int kind, const pc_tdl *tdl, size_t n_hid);

/* Check a model's fields against each other (the kind's shape rules, P, the
 * scalings, the names, finite parameters).  Returns 0 or PC_EINVAL with one
 * line in err. */
int pc_model_check(const pc_model *m, char *err, size_t errlen);

/* POSIX cksum CRC of n bytes (the first field `cksum` prints). */
unsigned long pc_model_cksum(const void *buf, size_t n);

/* Write the model to fp: '#' lines first ("# pcfit model file, format 1",
 * pc_io_provenance for `program`, then each of the n_notes notes as "# NOTE",
 * a note must be one line), then the body and the checksum.  Returns 0,
 * PC_EINVAL (pc_model_check fails, or a note holds a newline), PC_ENOMEM or
 * PC_EIO. */
int pc_model_write(FILE *fp, const pc_model *m, const char *program,
                   const char *const *notes, size_t n_notes);

/* Parse a model file's bytes buf[0..len) (`name` for the messages) into *m.
 * Returns 0; PC_EPARSE (any refusal of the format), PC_EINVAL (the fields do
 * not fit each other) or PC_ENOMEM, with one line in err and *m left empty. */
int pc_model_parse(const char *buf, size_t len, const char *name, pc_model *m, char *err,
                   size_t errlen);

/* Largest model file pc_model_read accepts (bytes). */
#define PC_MODEL_MAX_BYTES ((size_t)1 << 30)

/* Read the model file `path` ('-' = standard input) and parse it.  Returns 0,
 * PC_EIO (cannot open or read, or larger than PC_MODEL_MAX_BYTES), or an
 * error of pc_model_parse, with one line in err. */
int pc_model_read(const char *path, pc_model *m, char *err, size_t errlen);

/* Scale a record's raw columns u, y (n samples, the file's units) with the
 * model's scalings (eq. 13), the input replaced by zeros when m->zero_input:
 * u_out, y_out (may alias u, y). */
void pc_model_scale(const pc_model *m, const double *u, const double *y, size_t n,
                    double *u_out, double *y_out);

/* Predictions out[k] of the scaled output at targets t0+k, k < n, from the
 * scaled series u, y of length n_series (pc_model_scale):
 *   narx, arx: pc_narx_simulate with `horizon` (1 one-step-ahead, K > 1
 *              K-step-ahead, PC_NARX_FREERUN the free run);
 *   bp:        its output on the input window (one-step = simulation);
 *   elman:     its simulation over u[t0 .. t0+n-1] from h = 0 (horizon and y
 *              unused).
 * The same code as the fitting tool's evaluation, so a saved model predicts
 * exactly what it predicted when it was trained.  Allocates its scratch once.
 * Returns 0; PC_EINVAL (NULL pointers, n = 0, a model whose fields do not fit
 * each other); PC_ESHORT (t0 below the largest delay, or past the series);
 * PC_ENOMEM. */
int pc_model_predict(const pc_model *m, const double *u, const double *y, size_t n_series,
                     size_t t0, size_t n, size_t horizon, double *out);

/* Release the parameters and zero *m; a zeroed model is fine. */
void pc_model_free(pc_model *m);

#endif
