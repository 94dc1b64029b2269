/* pc_records.h -- measured records for system identification: a paired input
 * and output column read from a table file (pc_table: TSV, CSV or whitespace,
 * header row or '#' names, columns by name or 1-based number), and the min-max
 * scaling of eq. (13) fitted over chosen parts of several records (the
 * estimation data only, or everything given), with the checks a user's data
 * needs: a column constant where the scaling is fitted, and values outside
 * the fitted range (allowed in validation data, counted for the report). */
#ifndef PC_RECORDS_H
#define PC_RECORDS_H

#include <stddef.h>
#include "pc_data.h"
#include "pc_table.h"

/* One record: two columns of one table, in the file's own units. */
typedef struct {
    char *path;     /* the file as named ("-" = standard input) */
    size_t n;       /* number of samples (data rows) */
    double *u;      /* input column, n values */
    double *y;      /* output column, n values (NULL when absent: see
                       pc_record_read_opt) */
    size_t *line;   /* line number of each sample in the file (1-based) */
    size_t ucol;    /* 0-based column index of the input */
    size_t ycol;    /* 0-based column index of the output (PC_TABLE_ABSENT when absent) */
    char *uname;    /* the input column's name ("column N" when unnamed) */
    char *yname;    /* the output column's name (NULL when absent) */
} pc_record;

/* Read columns `ucol` and `ycol` (names or 1-based numbers, pc_table_find) of
 * the table `path` ('-' = standard input) into *r; only those two columns are
 * checked (pc_table_read_columns), so other columns may be empty or text.
 * Returns 0, or a pc_table error (PC_EIO, PC_EPARSE, PC_ESHORT, PC_ENOMEM) or
 * PC_EINVAL (no such column, or the two specs name the same column) with one
 * line in err naming the file, and *r left empty. */
int pc_record_read(const char *path, const char *ucol, const char *ycol, pc_record *r,
                   char *err, size_t errlen);

/* pc_record_read, except that with `output_optional` set a file without the
 * column `ycol` is read too: r->y and r->yname are then NULL and r->ycol is
 * PC_TABLE_ABSENT (a record of the input alone, for a simulation). */
int pc_record_read_opt(const char *path, const char *ucol, const char *ycol, int output_optional,
                       pc_record *r, char *err, size_t errlen);

/* Release a record's memory; a zeroed record is fine. */
void pc_record_free(pc_record *r);

/* Which column a scaling fit found constant (the `constant` output of
 * pc_records_scaling). */
enum { PC_RECORDS_INPUT = 1, PC_RECORDS_OUTPUT = 2 };

/* Fit the input scaling *su and the output scaling *sy to the smallest and
 * largest of the first n_use[i] samples of each record rec[i] (n_use NULL:
 * every sample), i < n_rec.  If a column is constant there (or the parts are
 * empty), returns PC_ENUMERIC with *constant set to PC_RECORDS_INPUT or
 * PC_RECORDS_OUTPUT and *value to the constant value; except that when
 * `input_may_be_constant` is set a constant input gets the scaling
 * [value, value + max(1, |value|)] instead (a control that discards the input).  PC_EINVAL
 * on NULL pointers or n_rec = 0. */
int pc_records_scaling(const pc_record *rec, const size_t *n_use, size_t n_rec,
                       int input_may_be_constant, pc_minmax *su, pc_minmax *sy,
                       int *constant, double *value);

/* Number of the n values x[i] outside [m->min, m->max]. */
size_t pc_records_outside(const pc_minmax *m, const double *x, size_t n);

#endif
