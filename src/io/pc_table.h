/* pc_table.h -- numeric tables read from text, the one reader of outside data
 * (records, irregularity files, results).  Accepted:
 *   - comma-separated (CSV), semicolon-separated or whitespace-separated
 *     columns (spaces, tabs): the first non-comment line decides (a ',' makes
 *     it CSV, else a ';' semicolon-separated, else blanks); blanks around a
 *     ','- or ';'-separated field are ignored;
 *   - '#' comment lines and blank lines anywhere (skipped);
 *   - column names from a header row (a first non-comment line none of whose
 *     fields is a number; "double-quoted" names are unquoted) or from the
 *     last '#' line before the data when it has as many fields as the data
 *     (the provenance-headed files this package writes);
 *   - LF or CRLF line ends, a UTF-8 byte-order mark at the start;
 *   - numbers as pc_parse_double takes them (finite decimals).
 * Refused, with one line "PATH: line N, column C: reason" (the column counted
 * from 1 as the fields are): a NUL byte, an empty field (a missing
 * value), a field that is not a number (NA, nan, inf, hexadecimal, blanks
 * inside, more than 511 bytes; a field that holds another delimiter than the
 * file's, or a decimal comma, gets a hint in parentheses naming the delimiter
 * found and the one the file was read with), a row whose field count differs
 * from the first data row's, a header row whose name count differs from the
 * data's (the column is the first one without a partner); without a column: a
 * file with no data, a read error.  pc_table_read_columns checks values and
 * names only in the columns it is asked for: an empty trailing column (a
 * trailing comma) or a sparse metadata column elsewhere is fine. */
#ifndef PC_TABLE_H
#define PC_TABLE_H

#include <stddef.h>
#include <stdio.h>

/* A numeric table. */
typedef struct {
    size_t nrow;       /* number of data rows */
    size_t ncol;       /* number of columns (the same in every row) */
    double *data;      /* nrow * ncol values, row-major */
    size_t *line;      /* line number of each data row in the file (1-based) */
    char **names;      /* ncol column names, or NULL when the columns are unnamed */
    char unnamed_why[160]; /* when names is NULL: why (e.g. the last '#' line has
                              another field count); "" if there was no header */
    size_t ncol_file;  /* number of fields per row in the file (>= ncol) */
    size_t *col;       /* pc_table_read_columns: the 0-based file column of each
                          kept column, or PC_TABLE_ABSENT; NULL otherwise */
} pc_table;

/* pc_table.col of an optional column the file does not have. */
#define PC_TABLE_ABSENT ((size_t)-1)

/* Read `path` ('-' = standard input) into *t.  Returns 0; PC_EIO (cannot open
 * or read), PC_EPARSE (any refusal above), PC_ESHORT (no data rows) or
 * PC_ENOMEM, each with one line in err (errlen bytes) and *t left empty. */
int pc_table_read(const char *path, pc_table *t, char *err, size_t errlen);

/* pc_table_read from the open stream `fp` (not closed), `path` standing for
 * it in messages. */
int pc_table_read_fp(FILE *fp, const char *path, pc_table *t, char *err, size_t errlen);

/* Read only the columns specs[0..n_spec-1] (each a name or a 1-based number,
 * as pc_table_find takes them; 1 <= n_spec <= 32) of `path` ('-' = standard
 * input) into *t: t->ncol = n_spec, column j holds spec j's values, t->col[j]
 * its file column, t->names (when the file names its columns) their names.
 * Only those columns are checked (numbers, names); the others need only keep
 * the row structure (the same field count on every row).  A spec whose bit is
 * set in `optional` may be absent: its column is then all NAN, t->col[j] is
 * PC_TABLE_ABSENT and its name "".  Returns 0; PC_EINVAL (NULL pointers, no or
 * too many specs, an empty spec, or a spec naming no column, with the
 * message of pc_table_find); the errors of pc_table_read. */
int pc_table_read_columns(const char *path, const char *const *specs, size_t n_spec,
                          unsigned optional, pc_table *t, char *err, size_t errlen);

/* Find the column `spec` of the table read from `path`: a column name, or
 * else a 1-based column number (all digits; a name made of digits wins).  Returns its 0-based index, or -1 with
 * one line in err naming the file, the spec and the columns there are (or why
 * the columns are unnamed). */
long pc_table_find(const pc_table *t, const char *path, const char *spec, char *err,
                   size_t errlen);

/* Index of the column called `name`, or -1 if absent or unnamed. */
long pc_table_column(const pc_table *t, const char *name);

/* Release the table's memory; a zeroed table is fine. */
void pc_table_free(pc_table *t);

#endif
