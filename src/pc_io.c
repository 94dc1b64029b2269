/* pc_io.c -- strict parsing, atomic output and table input (see pc_io.h). */
#define _POSIX_C_SOURCE 200809L
#include "pc_io.h"
#include "pc_blas.h"
#include "pc_err.h"
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

int pc_parse_double(const char *s, double *out)
{
    if (!s) return PC_EPARSE;
    while (isspace((unsigned char)*s)) s++;
    if (*s == '\0') return PC_EPARSE;
    char *end;
    errno = 0;
    double v = strtod(s, &end);
    if (end == s || errno == ERANGE || !isfinite(v)) return PC_EPARSE;
    while (isspace((unsigned char)*end)) end++;
    if (*end != '\0') return PC_EPARSE;
    *out = v;
    return PC_OK;
}

int pc_parse_u64(const char *s, uint64_t *out)
{
    if (!s || !isdigit((unsigned char)*s)) return PC_EPARSE;
    char *end;
    errno = 0;
    unsigned long long v = strtoull(s, &end, 10);
    if (errno == ERANGE || *end != '\0') return PC_EPARSE;
    *out = (uint64_t)v;
    return PC_OK;
}

int pc_out_open(pc_out *o, const char *path)
{
    memset(o, 0, sizeof *o);
    if (!path || strcmp(path, "-") == 0) {
        o->fp = stdout;
        return PC_OK;
    }
    size_t len = strlen(path);
    o->path = malloc(len + 1);
    o->tmp = malloc(len + 5);
    if (!o->path || !o->tmp) {
        free(o->path);
        free(o->tmp);
        memset(o, 0, sizeof *o);
        return PC_ENOMEM;
    }
    memcpy(o->path, path, len + 1);
    memcpy(o->tmp, path, len);
    memcpy(o->tmp + len, ".tmp", 5);
    o->fp = fopen(o->tmp, "w");
    if (!o->fp) {
        free(o->path);
        free(o->tmp);
        memset(o, 0, sizeof *o);
        return PC_EIO;
    }
    return PC_OK;
}

int pc_out_commit(pc_out *o)
{
    int rc = PC_OK;
    if (!o->fp) return PC_EIO;
    if (!o->path) {
        rc = (fflush(o->fp) == 0 && !ferror(o->fp)) ? PC_OK : PC_EIO;
        o->fp = NULL;
        return rc;
    }
    if (ferror(o->fp)) rc = PC_EIO;
    if (fclose(o->fp) != 0) rc = PC_EIO;
    o->fp = NULL;
    if (rc == PC_OK && rename(o->tmp, o->path) != 0) rc = PC_EIO;
    if (rc != PC_OK) remove(o->tmp);
    free(o->path);
    free(o->tmp);
    o->path = o->tmp = NULL;
    return rc;
}

void pc_out_abort(pc_out *o)
{
    if (o->fp && o->path) fclose(o->fp);
    if (o->tmp) remove(o->tmp);
    free(o->path);
    free(o->tmp);
    memset(o, 0, sizeof *o);
}

static void seterr(char *err, size_t errlen, const char *fmt, ...)
{
    if (!err || errlen == 0) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, errlen, fmt, ap);
    va_end(ap);
}

static void free_names(char **names, size_t n)
{
    if (!names) return;
    for (size_t i = 0; i < n; i++) free(names[i]);
    free(names);
}

/* Split a '#' header line into names; returns the count (names may be NULL on
 * allocation failure, then 0 is returned). */
static size_t split_names(const char *line, char ***out)
{
    char *copy = strdup(line + 1);
    if (!copy) { *out = NULL; return 0; }
    size_t n = 0, cap = 8;
    char **names = malloc(cap * sizeof *names);
    char *save = NULL;
    for (char *tok = strtok_r(copy, " \t\r\n", &save); tok && names;
         tok = strtok_r(NULL, " \t\r\n", &save)) {
        if (n == cap) {
            char **nn = realloc(names, 2 * cap * sizeof *names);
            if (!nn) { free_names(names, n); names = NULL; break; }
            names = nn;
            cap *= 2;
        }
        names[n] = strdup(tok);
        if (!names[n]) { free_names(names, n); names = NULL; break; }
        n++;
    }
    free(copy);
    *out = names;
    return names ? n : 0;
}

int pc_table_read(const char *path, pc_table *t, char *err, size_t errlen)
{
    memset(t, 0, sizeof *t);
    int use_stdin = strcmp(path, "-") == 0;
    FILE *fp = use_stdin ? stdin : fopen(path, "r");
    if (!fp) {
        seterr(err, errlen, "%s: cannot open: %s", path, strerror(errno));
        return PC_EIO;
    }
    char *line = NULL, *last_comment = NULL;
    size_t cap_line = 0, cap = 0, lineno = 0;
    ssize_t len;
    int rc = PC_OK;
    double *row = NULL;
    while ((len = getline(&line, &cap_line, fp)) != -1) {
        lineno++;
        char *s = line;
        while (isspace((unsigned char)*s)) s++;
        if (*s == '\0') continue;
        if (*s == '#') {
            if (t->nrow == 0) {
                free(last_comment);
                last_comment = strdup(s);
            }
            continue;
        }
        size_t nf = 0;
        char *save = NULL;
        for (char *tok = strtok_r(s, " \t\r\n", &save); tok;
             tok = strtok_r(NULL, " \t\r\n", &save)) {
            double v;
            if (pc_parse_double(tok, &v) != PC_OK) {
                seterr(err, errlen, "%s: line %zu: '%s' is not a number", path, lineno, tok);
                rc = PC_EPARSE;
                goto done;
            }
            if (t->nrow == 0) {
                double *nr = realloc(row, (nf + 1) * sizeof *nr);
                if (!nr) { rc = PC_ENOMEM; goto done; }
                row = nr;
                row[nf] = v;
            } else if (nf < t->ncol) {
                row[nf] = v;
            }
            nf++;
        }
        if (t->nrow == 0) {
            t->ncol = nf;
        } else if (nf != t->ncol) {
            seterr(err, errlen, "%s: line %zu: expected %zu fields, found %zu", path,
                   lineno, t->ncol, nf);
            rc = PC_EPARSE;
            goto done;
        }
        if (t->nrow == cap) {
            size_t ncap = cap ? 2 * cap : 1024;
            double *nd = realloc(t->data, ncap * t->ncol * sizeof *nd);
            if (!nd) { rc = PC_ENOMEM; goto done; }
            t->data = nd;
            cap = ncap;
        }
        memcpy(t->data + t->nrow * t->ncol, row, t->ncol * sizeof *row);
        t->nrow++;
    }
    if (ferror(fp)) {
        seterr(err, errlen, "%s: read error", path);
        rc = PC_EIO;
    } else if (t->nrow == 0) {
        seterr(err, errlen, "%s: no data rows", path);
        rc = PC_ESHORT;
    } else if (last_comment) {
        char **names;
        size_t n = split_names(last_comment, &names);
        if (n == t->ncol) t->names = names;
        else free_names(names, n);
    }
done:
    if (rc == PC_ENOMEM) seterr(err, errlen, "%s: out of memory", path);
    free(line);
    free(row);
    free(last_comment);
    if (!use_stdin) fclose(fp);
    if (rc != PC_OK) pc_table_free(t);
    return rc;
}

int pc_table_column(const pc_table *t, const char *name)
{
    if (!t->names) return -1;
    for (size_t i = 0; i < t->ncol; i++)
        if (strcmp(t->names[i], name) == 0) return (int)i;
    return -1;
}

void pc_table_free(pc_table *t)
{
    free(t->data);
    free_names(t->names, t->ncol);
    memset(t, 0, sizeof *t);
}


void pc_io_provenance(FILE *fp, const char *program)
{
    const char *c = getenv("PC_COMMIT");
    fprintf(fp, "# program: %s\n", program);
    fprintf(fp, "# commit: %s\n", c && *c ? c : "unknown");
    fprintf(fp, "# openblas_threads: %d\n", pc_blas_threads());
}

int pc_io_macro(FILE *fp, const char *name, const char *value)
{
    if (!name || !*name) return PC_EINVAL;
    for (const char *s = name; *s; s++)
        if (!isalpha((unsigned char)*s)) return PC_EINVAL;
    fprintf(fp, "\\newcommand{\\%s}{%s}\n", name, value);
    return PC_OK;
}

int pc_io_macrof(FILE *fp, const char *name, const char *fmt, ...)
{
    char buf[256];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    return pc_io_macro(fp, name, buf);
}

int pc_io_kv_get(const char *path, const char *key, double *val, char *err,
                 size_t errlen)
{
    FILE *fp = fopen(path, "r");
    if (!fp) {
        seterr(err, errlen, "%s: cannot open: %s", path, strerror(errno));
        return PC_EIO;
    }
    char *line = NULL;
    size_t cap = 0, lineno = 0, klen = strlen(key);
    int rc = PC_EINVAL;
    while (getline(&line, &cap, fp) != -1) {
        lineno++;
        char *s = line, *hash = strchr(line, '#');
        if (hash) *hash = '\0';
        while (isspace((unsigned char)*s)) s++;
        if (strncmp(s, key, klen) != 0) continue;
        char *e = s + klen;
        while (*e == ' ' || *e == '\t') e++;
        if (*e != '=') continue;
        if (pc_parse_double(e + 1, val) != PC_OK) {
            seterr(err, errlen, "%s: line %zu: value of '%s' is not a number", path, lineno, key);
            rc = PC_EPARSE;
        } else {
            rc = PC_OK;
        }
        break;
    }
    if (rc == PC_EINVAL) seterr(err, errlen, "%s: no key '%s'", path, key);
    free(line);
    fclose(fp);
    return rc;
}
