/* pc_io.c -- strict parsing, atomic output and table input (see pc_io.h). */
#define _POSIX_C_SOURCE 200809L
#include "pc_io.h"
#include "pc_blas.h"
#include "pc_build.h"
#include "pc_err.h"
#include "pc_locale.h"
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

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
    pc_locale_saved loc = pc_locale_c_begin(); /* "0.5" whatever LC_NUMERIC says */
    double v = strtod(s, &end);
    pc_locale_c_end(loc);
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
    /* A temporary of a name of its own, in the destination's folder (so that
     * the final rename stays within one file system): two outputs to one path,
     * in one run or in two, never write into the same temporary. */
    static const char suffix[] = ".tmp.XXXXXX";
    size_t len = strlen(path);
    o->path = malloc(len + 1);
    o->tmp = malloc(len + sizeof suffix);
    if (!o->path || !o->tmp) {
        free(o->path);
        free(o->tmp);
        memset(o, 0, sizeof *o);
        return PC_ENOMEM;
    }
    memcpy(o->path, path, len + 1);
    memcpy(o->tmp, path, len);
    memcpy(o->tmp + len, suffix, sizeof suffix);
    int fd = mkstemp(o->tmp);
    if (fd >= 0) {
        /* mkstemp's 0600, widened to what fopen would have created */
        mode_t mask = umask(0);
        umask(mask);
        if (fchmod(fd, 0666 & ~mask) != 0 || !(o->fp = fdopen(fd, "w"))) {
            close(fd);
            remove(o->tmp);
        }
    }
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

void pc_io_provenance(FILE *fp, const char *program)
{
    char v[64];
    pc_blas_version(v, sizeof v);
    fprintf(fp, "# program: %s\n", program);
    fprintf(fp, "# version: %s\n", pc_build_version());
    fprintf(fp, "# commit: %s\n", pc_build_commit());
    fprintf(fp, "# openblas_version: %s\n", v);
    fprintf(fp, "# openblas_core: %s\n", pc_blas_core());
    fprintf(fp, "# openblas_threads: %d\n", pc_blas_threads());
}

void pc_io_version(FILE *fp, const char *program)
{
    char v[64];
    pc_blas_version(v, sizeof v);
    const char *pin = getenv("OPENBLAS_CORETYPE");
    fprintf(fp, "%s %s\n", program, pc_build_version());
    fprintf(fp, "commit: %s\n", pc_build_commit());
    fprintf(fp, "openblas_version: %s\n", v);
    fprintf(fp, "openblas_core: %s\n", pc_blas_core());
    fprintf(fp, "openblas_coretype_variable: %s\n", pin && *pin ? pin : "unset");
    fprintf(fp, "openblas_threads: %d\n", pc_blas_threads());
    fprintf(fp, "openblas_config: %s\n", pc_blas_config());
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
    pc_locale_saved loc = pc_locale_c_begin();
    vsnprintf(buf, sizeof buf, fmt, ap);
    pc_locale_c_end(loc);
    va_end(ap);
    return pc_io_macro(fp, name, buf);
}

int pc_io_getline(FILE *fp, char **line, size_t *cap, size_t *len)
{
    errno = 0;
    ssize_t n = getline(line, cap, fp);
    if (n >= 0) {
        *len = (size_t)n;
        return 1;
    }
    /* glibc marks an allocation failure as a stream error with errno ENOMEM;
     * anything but a clean end of file is an error. */
    if (errno == ENOMEM) return PC_ENOMEM;
    if (ferror(fp) || !feof(fp)) return PC_EIO;
    return 0;
}

void pc_io_show(char *out, size_t n, const char *s, size_t len)
{
    if (n == 0) return;
    size_t k = 0;
    for (size_t i = 0; i < len; i++) {
        if (i == 40) {
            if (k + 4 <= n) memcpy(out + k, "...", 3), k += 3;
            break;
        }
        unsigned char c = (unsigned char)s[i];
        if (c >= 0x20 && c < 0x7f) {
            if (k + 2 > n) break;
            out[k++] = (char)c;
        } else {
            if (k + 5 > n) break;
            snprintf(out + k, 5, "\\x%02X", c);
            k += 4;
        }
    }
    out[k] = '\0';
}

int pc_io_kv_get(const char *path, const char *key, double *val, char *err,
                 size_t errlen)
{
    FILE *fp = fopen(path, "r");
    if (!fp) {
        pc_err_set(err, errlen, "%s: cannot open: %s", path, strerror(errno));
        return PC_EIO;
    }
    int rc = pc_io_kv_get_fp(fp, path, key, val, err, errlen);
    fclose(fp);
    return rc;
}

static int kv_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

int pc_io_kv_next(FILE *fp, char **line, size_t *cap, pc_io_kv_line *kv)
{
    size_t len;
    int got;
    while ((got = pc_io_getline(fp, line, cap, &len)) == 1) {
        kv->lineno++;
        kv->key = kv->value = NULL;
        kv->value_len = 0;
        const char *nul = memchr(*line, '\0', len);
        kv->nul_at = nul ? (size_t)(nul - *line) + 1 : 0;
        if (nul) return 1;
        char *s = *line, *hash = strchr(s, '#');
        if (hash) *hash = '\0';
        while (kv_blank(*s)) s++;
        if (*s == '\0') continue;
        char *eq = strchr(s, '=');
        if (!eq) return 1;
        char *e = eq, *v = eq + 1, *ve = v + strlen(v);
        while (e > s && kv_blank(e[-1])) e--;
        *e = '\0';
        while (kv_blank(*v)) v++;
        while (ve > v && kv_blank(ve[-1])) *--ve = '\0';
        kv->key = s;
        kv->value = v;
        kv->value_len = (size_t)(ve - v);
        return 1;
    }
    return got;
}

int pc_io_kv_get_fp(FILE *fp, const char *name, const char *key, double *val, char *err,
                    size_t errlen)
{
    char *line = NULL;
    size_t cap = 0;
    pc_io_kv_line kv = {0};
    int rc = PC_EINVAL, got;
    while ((got = pc_io_kv_next(fp, &line, &cap, &kv)) == 1) {
        if (kv.nul_at) {
            pc_err_set(err, errlen, "%s: line %zu: contains a NUL byte", name, kv.lineno);
            rc = PC_EPARSE;
            break;
        }
        if (!kv.key || key[0] == '\0' || strcmp(kv.key, key) != 0) continue;
        double x;
        if (pc_parse_double(kv.value, &x) != PC_OK) {
            char shown[200];
            pc_io_show(shown, sizeof shown, kv.value, kv.value_len);
            pc_err_set(err, errlen, "%s: line %zu: value of '%s' is not a number: '%s'", name,
                   kv.lineno, key, shown);
            rc = PC_EPARSE;
        } else {
            *val = x;
            rc = PC_OK;
        }
        break;
    }
    if (got < 0) {
        rc = got;
        pc_err_set(err, errlen, "%s: %s", name, got == PC_ENOMEM ? "out of memory" : "read error");
    } else if (rc == PC_EINVAL) {
        pc_err_set(err, errlen, "%s: no key '%s'", name, key);
    }
    free(line);
    return rc;
}
