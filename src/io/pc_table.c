/* pc_table.c -- the strict table reader of pc_table.h.  One pass over the
 * lines (getline, so line length is bounded only by memory and an embedded
 * NUL is seen), rows appended to a doubling buffer: time linear in the file's
 * size, memory about 8 bytes per value and 8 per row plus one line. */
#define _POSIX_C_SOURCE 200809L
#include "pc_table.h"
#include "pc_err.h"
#include "pc_io.h"
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

/* A field of a line: [s, s + len). */
typedef struct {
    const char *s;
    size_t len;
} field;

/* Split `line` (NUL-terminated, no newline) into fields: on the delimiter
 * `delim` (',' or ';', blanks around a field ignored) or, for delim 0, on runs
 * of blanks.  Returns the count, or (size_t)-1 if out of memory; *fv is grown
 * as needed. */
static size_t split(const char *line, char delim, field **fv, size_t *cap)
{
    const char set[2] = {delim, '\0'};
    size_t n = 0;
    const char *p = line;
    for (;;) {
        const char *a, *b;
        if (delim) {
            a = p;
            b = a + strcspn(a, set);
            while (a < b && blank(*a)) a++;
            const char *e = b;
            while (e > a && blank(e[-1])) e--;
            if (n == *cap) {
                size_t nc = *cap ? 2 * *cap : 16;
                field *nv = realloc(*fv, nc * sizeof *nv);
                if (!nv) return (size_t)-1;
                *fv = nv, *cap = nc;
            }
            (*fv)[n].s = a, (*fv)[n].len = (size_t)(e - a), n++;
            if (*b != delim) break;
            p = b + 1;
        } else {
            while (blank(*p)) p++;
            if (!*p) break;
            a = p;
            while (*p && !blank(*p)) p++;
            b = p;
            if (n == *cap) {
                size_t nc = *cap ? 2 * *cap : 16;
                field *nv = realloc(*fv, nc * sizeof *nv);
                if (!nv) return (size_t)-1;
                *fv = nv, *cap = nc;
            }
            (*fv)[n].s = a, (*fv)[n].len = (size_t)(b - a), n++;
        }
    }
    return n;
}

/* Parse one field as a number into *v; the field is copied so that the
 * strict whole-string parser sees exactly it. */
static int number(const field *f, double *v, char *buf, size_t bufcap)
{
    if (f->len == 0 || f->len >= bufcap) return PC_EPARSE;
    memcpy(buf, f->s, f->len);
    buf[f->len] = '\0';
    return pc_parse_double(buf, v);
}

static void free_names(char **names, size_t n)
{
    if (!names) return;
    for (size_t i = 0; i < n; i++) free(names[i]);
    free(names);
}

/* Names from fields (header quotes removed); NULL if out of memory. */
static char **make_names(const field *fv, size_t n)
{
    char **names = calloc(n ? n : 1, sizeof *names);
    if (!names) return NULL;
    for (size_t i = 0; i < n; i++) {
        const char *s = fv[i].s;
        size_t len = fv[i].len;
        if (len >= 2 && s[0] == '"' && s[len - 1] == '"') s++, len -= 2;
        names[i] = malloc(len + 1);
        if (!names[i]) { free_names(names, n); return NULL; }
        memcpy(names[i], s, len);
        names[i][len] = '\0';
    }
    return names;
}

/* The field (1-based, counted as `split` counts them) that byte `off` of
 * `s` falls in, for a message about a byte rather than a field. */
static size_t column_of(const char *s, size_t off, char delim)
{
    size_t col = 0;
    for (size_t i = 0; i <= off; i++) {
        if (delim) {
            if (i == 0) col = 1;
            else if (s[i - 1] == delim) col++;
        } else if (!blank(s[i]) && (i == 0 || blank(s[i - 1]))) {
            col++;
        }
    }
    return col ? col : 1;
}

static const char *UTF8_BOM = "\xEF\xBB\xBF";

int pc_table_read(const char *path, pc_table *t, char *err, size_t errlen)
{
    memset(t, 0, sizeof *t);
    int use_stdin = strcmp(path, "-") == 0;
    FILE *fp = use_stdin ? stdin : fopen(path, "r");
    if (!fp) {
        pc_err_set(err, errlen, "%s: cannot open: %s", path, strerror(errno));
        return PC_EIO;
    }
    int rc = pc_table_read_fp(fp, path, t, err, errlen);
    if (!use_stdin) fclose(fp);
    return rc;
}

/* The columns a selective read keeps (NULL: every column, each checked). */
typedef struct {
    const char *const *specs; /* column specs (names or 1-based numbers) */
    size_t n;
    unsigned optional;        /* bit j: spec j may be absent */
} selection;

/* Why the field `f` (not a number) may be a delimiter problem: a hint in
 * parentheses, or "" (hint has room for 200 bytes). */
static void delimiter_hint(const field *f, char delim, size_t first_line, char *hint, size_t cap)
{
    const char *fs = f->s;
    size_t n = f->len;
    int semi = memchr(fs, ';', n) != NULL, comma = memchr(fs, ',', n) != NULL;
    int blanks = 0;
    for (size_t i = 0; i < n; i++) blanks |= blank(fs[i]);
    hint[0] = '\0';
    if (delim == ',' && semi)
        snprintf(hint, cap, " (it holds ';': the file is read as ','-separated because line %zu, "
                 "its first, has a ','; a ';'-separated file must have no ',' on its first line)",
                 first_line);
    else if (delim == ';' && comma)
        snprintf(hint, cap, " (a decimal comma? the file is ';'-separated, and numbers take '.' "
                 "as the decimal point)");
    else if (delim == 0 && (semi || comma))
        snprintf(hint, cap, " (it holds '%c': the file is read as blank-separated because line "
                 "%zu, its first, has no ',' or ';')", comma ? ',' : ';', first_line);
    else if (delim && blanks)
        snprintf(hint, cap, " (blanks inside a '%c'-separated field)", delim);
}

/* A hint for a row whose field count is wrong: the line holds a delimiter
 * other than the file's (in parentheses with a leading "; ", or ""). */
static void count_hint(const char *line, char delim, size_t first_line, char *hint, size_t cap)
{
    hint[0] = '\0';
    const char *other = delim != ',' && strchr(line, ',') ? "," : delim != ';' && strchr(line, ';') ? ";" : NULL;
    if (other)
        snprintf(hint, cap, "; the line holds '%s', but the file is read as %s-separated, as "
                 "decided by line %zu, its first", other,
                 delim == ',' ? "','" : delim == ';' ? "';'" : "blank", first_line);
}

/* The message of a column spec that names no column of the file. */
static void not_found(const char *path, const char *spec, char **names, size_t ncol,
                      const char *unnamed_why, int numeric, char *err, size_t errlen)
{
    if (numeric) {
        pc_err_set(err, errlen, "%s: no column %s (the table has %zu)", path, spec, ncol);
        return;
    }
    if (!names) {
        pc_err_set(err, errlen, "%s: no column named '%s': the columns are unnamed (%s); "
               "give a header row or choose a column by number",
               path, spec, unnamed_why[0] ? unnamed_why : "no header row or '#' line");
        return;
    }
    char list[256];
    size_t k = 0;
    for (size_t i = 0; i < ncol && k + 1 < sizeof list; i++) {
        int w = snprintf(list + k, sizeof list - k, "%s%s", i ? ", " : "",
                         names[i][0] ? names[i] : "(unnamed)");
        if (w < 0) break;
        k += (size_t)w;
    }
    if (k >= sizeof list) snprintf(list + sizeof list - 4, 4, "...");
    pc_err_set(err, errlen, "%s: no column named '%s' (columns: %s)", path, spec, list);
}

/* Index of `spec` among the columns (a name first, then a 1-based number),
 * or -1 (*numeric set when the spec is all digits). */
static long resolve(const char *spec, char **names, size_t ncol, int *numeric)
{
    *numeric = 0;
    if (names)
        for (size_t i = 0; i < ncol; i++)
            if (strcmp(names[i], spec) == 0) return (long)i;
    if (spec[0] && strspn(spec, "0123456789") == strlen(spec)) {
        *numeric = 1;
        errno = 0;
        unsigned long long k = strtoull(spec, NULL, 10);
        if (errno == 0 && k >= 1 && k <= ncol) return (long)(k - 1);
    }
    return -1;
}

static int read_table(FILE *fp, const char *path, const selection *sel, pc_table *t, char *err,
                      size_t errlen)
{
    memset(t, 0, sizeof *t);
    char *line = NULL, *comment = NULL;
    size_t cap_line = 0, lineno = 0, comment_line = 0, cap_rows = 0, fcap = 0, len = 0;
    size_t header_line = 0, first_line = 0, nfile = 0;
    field *fv = NULL;
    char **header = NULL, **comment_names = NULL;
    size_t nheader = 0, ncomment = 0;
    double *row = NULL;
    long *keep = NULL;     /* selective read: file column of each kept column, -1 absent */
    char *wanted = NULL;   /* selective read: 1 for the file columns kept */
    char delim = 0;
    int decided = 0, rc = PC_OK, got;
    char num[512], shown[200], hint[240], missing[400] = "";
    while ((got = pc_io_getline(fp, &line, &cap_line, &len)) == 1) {
        lineno++;
        size_t n = len;
        char *s = line;
        if (lineno == 1 && n >= 3 && memcmp(s, UTF8_BOM, 3) == 0) s += 3, n -= 3;
        const char *nul = memchr(s, '\0', n);
        if (nul) {
            char c = decided ? delim : memchr(s, ',', n) ? ',' : 0;
            size_t off = (size_t)(nul - s);
            pc_err_set(err, errlen, "%s: line %zu, column %zu: contains a NUL byte (byte %zu)",
                   path, lineno, column_of(s, off, c), off + 1 + (size_t)(s - line));
            rc = PC_EPARSE;
            goto done;
        }
        while (n > 0 && (s[n - 1] == '\n' || s[n - 1] == '\r')) s[--n] = '\0';
        while (blank(*s)) s++;
        if (*s == '\0') continue;
        if (*s == '#') {
            if (t->nrow == 0 && !header) {
                free(comment);
                comment = strdup(s + 1);
                if (!comment) { rc = PC_ENOMEM; goto done; }
                comment_line = lineno;
            }
            continue;
        }
        if (!decided) {
            /* The first non-comment line decides: ',' (CSV), else ';', else
             * blanks. */
            delim = strchr(s, ',') ? ',' : strchr(s, ';') ? ';' : 0;
            decided = 1;
            first_line = lineno;
        }
        size_t nf = split(s, delim, &fv, &fcap);
        if (nf == (size_t)-1) { rc = PC_ENOMEM; goto done; }
        if (t->nrow == 0 && !header) {
            /* The first non-comment line is a header row when none of its
             * fields is a number (a row with some numbers is data, so that a
             * malformed first row is reported, not taken for names). */
            int any_number = 0;
            for (size_t i = 0; i < nf && !any_number; i++) {
                double v;
                if (number(&fv[i], &v, num, sizeof num) == PC_OK) any_number = 1;
            }
            if (!any_number) {
                /* An empty name is refused only where the column is read:
                 * a selective read checks the names it uses. */
                for (size_t i = 0; i < nf && !sel; i++)
                    if (fv[i].len == 0) {
                        pc_err_set(err, errlen, "%s: line %zu, column %zu: empty name in the header row",
                               path, lineno, i + 1);
                        rc = PC_EPARSE;
                        goto done;
                    }
                header = make_names(fv, nf);
                if (!header) { rc = PC_ENOMEM; goto done; }
                nheader = nf;
                header_line = lineno;
                continue;
            }
        }
        if (t->nrow == 0) {
            if (header && nheader != nf) {
                size_t c = (nheader < nf ? nheader : nf) + 1;
                count_hint(s, delim, first_line, hint, sizeof hint);
                pc_err_set(err, errlen, "%s: line %zu, column %zu: the header row (line %zu) has %zu "
                       "name%s, the data %zu field%s (%s%s)", path, lineno, c, header_line, nheader,
                       nheader == 1 ? "" : "s", nf, nf == 1 ? "" : "s",
                       nheader < nf ? "a field without a name" : "a name without data", hint);
                rc = PC_EPARSE;
                goto done;
            }
            nfile = nf;
            if (!header && comment) {
                /* The last '#' line before the data names the columns when
                 * it has as many fields as the data. */
                size_t nc = split(comment, delim, &fv, &fcap);
                if (nc == (size_t)-1) { rc = PC_ENOMEM; goto done; }
                if (nc == nfile) {
                    comment_names = make_names(fv, nc);
                    if (!comment_names) { rc = PC_ENOMEM; goto done; }
                    ncomment = nc;
                } else {
                    snprintf(t->unnamed_why, sizeof t->unnamed_why,
                             "the last '#' line before the data (line %zu) has %zu fields, the data %zu",
                             comment_line, nc, nfile);
                }
                nf = split(s, delim, &fv, &fcap); /* fv again holds this line's fields */
                if (nf == (size_t)-1) { rc = PC_ENOMEM; goto done; }
            }
            char **names = header ? header : comment_names;
            if (sel) {
                keep = malloc(sel->n * sizeof *keep);
                wanted = calloc(nfile, 1);
                if (!keep || !wanted) { rc = PC_ENOMEM; goto done; }
                for (size_t j = 0; j < sel->n; j++) {
                    int numeric;
                    keep[j] = resolve(sel->specs[j], names, nfile, &numeric);
                    if (keep[j] < 0 && !((sel->optional >> j) & 1) && !missing[0]) {
                        /* Read on, the numeric columns checked, so that
                         * the message names a malformed file's first
                         * problem too (it may be the wrong file). */
                        not_found(path, sel->specs[j], names, nfile, t->unnamed_why, numeric,
                                  missing, sizeof missing);
                    }
                    if (keep[j] >= 0 && !missing[0]) {
                        if (names && names[keep[j]][0] == '\0') {
                            pc_err_set(err, errlen, "%s: line %zu, column %ld: empty name in the "
                                       "header row", path, header ? header_line : comment_line,
                                       keep[j] + 1);
                            rc = PC_EPARSE;
                            goto done;
                        }
                        wanted[keep[j]] = 1;
                    }
                }
                if (missing[0]) {
                    /* Every column that starts with a number is checked
                     * throughout (a text or empty column is left alone). */
                    for (size_t i = 0; i < nfile; i++) {
                        double v;
                        wanted[i] = number(&fv[i], &v, num, sizeof num) == PC_OK;
                    }
                }
                t->ncol = sel->n;
            } else {
                t->ncol = nf;
            }
            row = malloc(t->ncol * sizeof *row); /* ncol >= 1: the line is not blank */
            if (!row) { rc = PC_ENOMEM; goto done; }
        } else if (nf != nfile) {
            size_t c = (nf < nfile ? nf : nfile) + 1;
            count_hint(s, delim, first_line, hint, sizeof hint);
            pc_err_set(err, errlen, "%s: line %zu, column %zu: %zu field%s, expected %zu as on line "
                   "%zu (%s%s)", path, lineno, c, nf, nf == 1 ? "" : "s", nfile, t->line[0],
                   nf < nfile ? "a missing field" : "an extra field", hint);
            rc = PC_EPARSE;
            goto done;
        }
        for (size_t i = 0; i < nf; i++) {
            if (wanted && !wanted[i]) continue; /* a column not asked for is not read */
            double v;
            if (fv[i].len == 0) {
                if (missing[0]) continue; /* the trailing empty column of many CSVs */
                pc_err_set(err, errlen, "%s: line %zu, column %zu: empty field (missing value)",
                       path, lineno, i + 1);
                rc = PC_EPARSE;
                goto done;
            }
            if (number(&fv[i], &v, num, sizeof num) != PC_OK) {
                pc_io_show(shown, sizeof shown, fv[i].s, fv[i].len);
                delimiter_hint(&fv[i], delim, first_line, hint, sizeof hint);
                pc_err_set(err, errlen, "%s: line %zu, column %zu: '%s' is not a number%s", path,
                       lineno, i + 1, shown, hint);
                rc = PC_EPARSE;
                goto done;
            }
            if (!sel) row[i] = v;
            else
                for (size_t j = 0; j < sel->n; j++)
                    if (keep[j] == (long)i) row[j] = v;
        }
        if (sel)
            for (size_t j = 0; j < sel->n; j++)
                if (keep[j] < 0) row[j] = NAN;
        if (t->nrow == cap_rows) {
            /* Doubling: amortised O(1) per row; glibc grows blocks this large
             * by remapping, so the data is not copied. */
            size_t nc = cap_rows ? 2 * cap_rows : 1024;
            if (nc > SIZE_MAX / sizeof(double) / t->ncol || nc > SIZE_MAX / sizeof(size_t)) {
                rc = PC_ENOMEM;
                goto done;
            }
            double *nd = realloc(t->data, nc * t->ncol * sizeof *nd);
            if (!nd) { rc = PC_ENOMEM; goto done; }
            t->data = nd;
            size_t *nl = realloc(t->line, nc * sizeof *nl);
            if (!nl) { rc = PC_ENOMEM; goto done; }
            t->line = nl;
            cap_rows = nc;
        }
        memcpy(t->data + t->nrow * t->ncol, row, t->ncol * sizeof *row);
        t->line[t->nrow] = lineno;
        t->nrow++;
    }
    if (got < 0) {
        rc = got;
        if (rc == PC_EIO) pc_err_set(err, errlen, "%s: read error", path);
    } else if (missing[0]) {
        pc_err_set(err, errlen, "%s", missing);
        rc = PC_EINVAL;
    } else if (t->nrow == 0) {
        pc_err_set(err, errlen, "%s: no data rows", path);
        rc = PC_ESHORT;
    } else if (!sel) {
        if (header) t->names = header, header = NULL, nheader = 0;
        else if (comment_names) t->names = comment_names, comment_names = NULL, ncomment = 0;
    } else {
        /* The kept columns' names and file columns. */
        char **names = header ? header : comment_names;
        t->col = malloc(sel->n * sizeof *t->col);
        if (!t->col) rc = PC_ENOMEM;
        for (size_t j = 0; j < sel->n && rc == PC_OK; j++) t->col[j] = keep[j] < 0 ? PC_TABLE_ABSENT : (size_t)keep[j];
        if (rc == PC_OK && names) {
            t->names = calloc(sel->n, sizeof *t->names);
            if (!t->names) rc = PC_ENOMEM;
            for (size_t j = 0; j < sel->n && rc == PC_OK; j++) {
                const char *nm = keep[j] < 0 ? "" : names[keep[j]];
                t->names[j] = strdup(nm);
                if (!t->names[j]) rc = PC_ENOMEM;
            }
        }
        t->ncol_file = nfile;
    }
    if (rc == PC_OK && !sel) t->ncol_file = t->ncol;
done:
    if (rc == PC_ENOMEM) pc_err_set(err, errlen, "%s: out of memory", path);
    if (missing[0] && rc == PC_EPARSE) {
        /* Both problems on one line: the missing column, then the first
         * problem of the file read whole (its own "PATH: " dropped). */
        char both[1024];
        size_t skip = strlen(path) + 2;
        snprintf(both, sizeof both, "%s; and %s", missing, strlen(err) > skip ? err + skip : err);
        pc_err_set(err, errlen, "%s", both);
        rc = PC_EINVAL;
    }
    free(line);
    free(row);
    free(fv);
    free(comment);
    free(keep);
    free(wanted);
    free_names(header, nheader);
    free_names(comment_names, ncomment);
    if (rc != PC_OK) pc_table_free(t);
    return rc;
}

int pc_table_read_fp(FILE *fp, const char *path, pc_table *t, char *err, size_t errlen)
{
    return read_table(fp, path, NULL, t, err, errlen);
}

int pc_table_read_columns(const char *path, const char *const *specs, size_t n_spec,
                          unsigned optional, pc_table *t, char *err, size_t errlen)
{
    memset(t, 0, sizeof *t);
    if (!path || !specs || n_spec == 0 || n_spec > sizeof(unsigned) * 8) return PC_EINVAL;
    for (size_t j = 0; j < n_spec; j++)
        if (!specs[j] || !specs[j][0]) {
            pc_err_set(err, errlen, "%s: an empty column name", path);
            return PC_EINVAL;
        }
    int use_stdin = strcmp(path, "-") == 0;
    FILE *fp = use_stdin ? stdin : fopen(path, "r");
    if (!fp) {
        pc_err_set(err, errlen, "%s: cannot open: %s", path, strerror(errno));
        return PC_EIO;
    }
    selection sel = {specs, n_spec, optional};
    int rc = read_table(fp, path, &sel, t, err, errlen);
    if (!use_stdin) fclose(fp);
    return rc;
}

long pc_table_column(const pc_table *t, const char *name)
{
    if (!t->names) return -1;
    for (size_t i = 0; i < t->ncol; i++)
        if (strcmp(t->names[i], name) == 0) return (long)i;
    return -1;
}

long pc_table_find(const pc_table *t, const char *path, const char *spec, char *err,
                   size_t errlen)
{
    /* A name first, so that a column whose name is all digits can be had. */
    int numeric;
    long c = resolve(spec, t->names, t->ncol, &numeric);
    if (c < 0) not_found(path, spec, t->names, t->ncol, t->unnamed_why, numeric, err, errlen);
    return c;
}

void pc_table_free(pc_table *t)
{
    free(t->data);
    free(t->line);
    free(t->col);
    free_names(t->names, t->ncol);
    memset(t, 0, sizeof *t);
}
