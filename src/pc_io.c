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
    /* The syntax first, so that strtod's extensions (blanks, hexadecimal,
     * inf, nan) never get through. */
    const char *p = s;
    if (*p == '+' || *p == '-') p++;
    size_t digits = 0;
    while (isdigit((unsigned char)*p)) p++, digits++;
    if (*p == '.') {
        p++;
        while (isdigit((unsigned char)*p)) p++, digits++;
    }
    if (digits == 0) return PC_EPARSE;
    if (*p == 'e' || *p == 'E') {
        p++;
        if (*p == '+' || *p == '-') p++;
        if (!isdigit((unsigned char)*p)) return PC_EPARSE;
        while (isdigit((unsigned char)*p)) p++;
    }
    if (*p != '\0') return PC_EPARSE;
    char *end;
    errno = 0;
    double v = strtod(s, &end);
    if (end != p || !isfinite(v)) return PC_EPARSE;
    /* ERANGE with a finite result is underflow: the subnormal or zero strtod
     * returned is the nearest double, which is what was asked for. */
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
        char *v = e + 1, *ve = v + strlen(v);
        while (*v == ' ' || *v == '\t') v++;
        while (ve > v && isspace((unsigned char)ve[-1])) *--ve = '\0';
        if (pc_parse_double(v, val) != PC_OK) {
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
