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

/* Split `line` (NUL-terminated, no newline) into fields: on commas (csv) or on
 * runs of blanks.  Returns the count, or (size_t)-1 if out of memory; *fv is
 * grown as needed. */
static size_t split(const char *line, int csv, field **fv, size_t *cap)
{
    size_t n = 0;
    const char *p = line;
    for (;;) {
        const char *a, *b;
        if (csv) {
            a = p;
            b = a + strcspn(a, ",");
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
            if (*b != ',') break;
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
static size_t column_of(const char *s, size_t off, int csv)
{
    size_t col = 0;
    for (size_t i = 0; i <= off; i++) {
        if (csv) {
            if (i == 0) col = 1;
            else if (s[i - 1] == ',') col++;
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

int pc_table_read_fp(FILE *fp, const char *path, pc_table *t, char *err, size_t errlen)
{
    memset(t, 0, sizeof *t);
    char *line = NULL, *comment = NULL;
    size_t cap_line = 0, lineno = 0, comment_line = 0, cap_rows = 0, fcap = 0, len = 0;
    size_t header_line = 0;
    field *fv = NULL;
    char **header = NULL;
    size_t nheader = 0;
    double *row = NULL;
    int csv = -1, rc = PC_OK, got;
    char num[512], shown[200];
    while ((got = pc_io_getline(fp, &line, &cap_line, &len)) == 1) {
        lineno++;
        size_t n = len;
        char *s = line;
        if (lineno == 1 && n >= 3 && memcmp(s, UTF8_BOM, 3) == 0) s += 3, n -= 3;
        const char *nul = memchr(s, '\0', n);
        if (nul) {
            int c = csv >= 0 ? csv : memchr(s, ',', n) != NULL;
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
        if (csv < 0) csv = strchr(s, ',') != NULL;
        size_t nf = split(s, csv, &fv, &fcap);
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
                for (size_t i = 0; i < nf; i++)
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
                pc_err_set(err, errlen, "%s: line %zu, column %zu: the header row (line %zu) has %zu "
                       "name%s, the data %zu field%s (%s)", path, lineno, c, header_line, nheader,
                       nheader == 1 ? "" : "s", nf, nf == 1 ? "" : "s",
                       nheader < nf ? "a field without a name" : "a name without data");
                rc = PC_EPARSE;
                goto done;
            }
            row = malloc(nf * sizeof *row); /* nf >= 1: the line is not blank */
            if (!row) { rc = PC_ENOMEM; goto done; }
            t->ncol = nf;
        } else if (nf != t->ncol) {
            size_t c = (nf < t->ncol ? nf : t->ncol) + 1;
            pc_err_set(err, errlen, "%s: line %zu, column %zu: %zu field%s, expected %zu as on line "
                   "%zu (%s)", path, lineno, c, nf, nf == 1 ? "" : "s", t->ncol, t->line[0],
                   nf < t->ncol ? "a missing field" : "an extra field");
            rc = PC_EPARSE;
            goto done;
        }
        for (size_t i = 0; i < nf; i++) {
            if (fv[i].len == 0) {
                pc_err_set(err, errlen, "%s: line %zu, column %zu: empty field (missing value)",
                       path, lineno, i + 1);
                rc = PC_EPARSE;
                goto done;
            }
            if (number(&fv[i], &row[i], num, sizeof num) != PC_OK) {
                pc_io_show(shown, sizeof shown, fv[i].s, fv[i].len);
                pc_err_set(err, errlen, "%s: line %zu, column %zu: '%s' is not a number", path,
                       lineno, i + 1, shown);
                rc = PC_EPARSE;
                goto done;
            }
        }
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
    } else if (t->nrow == 0) {
        pc_err_set(err, errlen, "%s: no data rows", path);
        rc = PC_ESHORT;
    } else if (header) {
        t->names = header;
        header = NULL;
    } else if (comment) {
        size_t nf = split(comment, csv > 0, &fv, &fcap);
        if (nf == (size_t)-1) {
            rc = PC_ENOMEM;
        } else if (nf == t->ncol) {
            t->names = make_names(fv, nf);
            if (!t->names) rc = PC_ENOMEM;
        } else {
            snprintf(t->unnamed_why, sizeof t->unnamed_why,
                     "the last '#' line before the data (line %zu) has %zu fields, the data %zu",
                     comment_line, nf, t->ncol);
        }
    }
done:
    if (rc == PC_ENOMEM) pc_err_set(err, errlen, "%s: out of memory", path);
    free(line);
    free(row);
    free(fv);
    free(comment);
    free_names(header, nheader);
    if (rc != PC_OK) pc_table_free(t);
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
    long c = pc_table_column(t, spec);
    if (c >= 0) return c;
    if (spec[0] && strspn(spec, "0123456789") == strlen(spec)) {
        errno = 0;
        unsigned long long k = strtoull(spec, NULL, 10);
        if (errno == 0 && k >= 1 && k <= t->ncol) return (long)(k - 1);
        pc_err_set(err, errlen, "%s: no column %s (the table has %zu)", path, spec, t->ncol);
        return -1;
    }
    if (!t->names) {
        pc_err_set(err, errlen, "%s: no column named '%s': the columns are unnamed (%s); "
               "give a header row or choose a column by number",
               path, spec, t->unnamed_why[0] ? t->unnamed_why : "no header row or '#' line");
        return -1;
    }
    char list[256];
    size_t k = 0;
    for (size_t i = 0; i < t->ncol && k + 1 < sizeof list; i++) {
        int w = snprintf(list + k, sizeof list - k, "%s%s", i ? ", " : "", t->names[i]);
        if (w < 0) break;
        k += (size_t)w;
    }
    if (k >= sizeof list) snprintf(list + sizeof list - 4, 4, "...");
    pc_err_set(err, errlen, "%s: no column named '%s' (columns: %s)", path, spec, list);
    return -1;
}

void pc_table_free(pc_table *t)
{
    free(t->data);
    free(t->line);
    free_names(t->names, t->ncol);
    memset(t, 0, sizeof *t);
}
