/* pc_scores.c -- the Table 1 metrics and their files (see pc_scores.h). */
#define _POSIX_C_SOURCE 200809L
#include "pc_scores.h"
#include "pc_err.h"
#include "pc_io.h"
#include "pc_locale.h"
#include "pc_metrics.h"
#include "pc_table.h"
#include <errno.h>
#include <stdlib.h>
#include <string.h>

int pc_scores_compute(const double *t, const double *out, size_t n_tr, size_t n_te,
                      pc_scores *s)
{
    int rc;
    s->n_train = n_tr;
    s->n_test = n_te;
    if ((rc = pc_metrics_rmse(t, out, n_tr, &s->train_rmse)) ||
        (rc = pc_metrics_r(t, out, n_tr, &s->train_r)) ||
        (rc = pc_metrics_linfit(t, out, n_tr, &s->train_a, &s->train_b)) ||
        (rc = pc_metrics_rmse(t + n_tr, out + n_tr, n_te, &s->test_rmse)) ||
        (rc = pc_metrics_r(t + n_tr, out + n_tr, n_te, &s->test_r)) ||
        (rc = pc_metrics_linfit(t + n_tr, out + n_tr, n_te, &s->test_a, &s->test_b)))
        return rc;
    return PC_OK;
}

static const char *const NAMES[] = {"train_rmse", "test_rmse", "train_r", "test_r",
                                    "train_a",    "train_b",   "test_a",  "test_b"};

static double *field(pc_scores *s, int i)
{
    double *f[] = {&s->train_rmse, &s->test_rmse, &s->train_r, &s->test_r,
                   &s->train_a,    &s->train_b,   &s->test_a,  &s->test_b};
    return f[i];
}

void pc_scores_write(FILE *fp, const pc_scores *s)
{
    pc_scores c = *s;
    pc_locale_saved loc = pc_locale_c_begin();
    fprintf(fp, "# n_train_targets = %zu\n# n_test_targets = %zu\n# metric\tvalue\n",
            s->n_train, s->n_test);
    for (int i = 0; i < 8; i++) fprintf(fp, "%s\t%.10g\n", NAMES[i], *field(&c, i));
    pc_locale_c_end(loc);
}

int pc_scores_read(const char *path, pc_scores *s, char *err, size_t errlen)
{
    FILE *fp = fopen(path, "r");
    if (!fp) {
        pc_err_set(err, errlen, "%s: cannot open: %s", path, strerror(errno));
        return PC_EIO;
    }
    int rc = pc_scores_read_fp(fp, path, s, err, errlen);
    fclose(fp);
    return rc;
}

static int blank(char c) { return c == ' ' || c == '\t'; }

int pc_scores_read_fp(FILE *fp, const char *path, pc_scores *s, char *err, size_t errlen)
{
    /* The file mixes a name column with numbers: read it line by line, every
     * non-comment line exactly "NAME<blanks>NUMBER" (pc_parse_double).  The
     * values go to a copy, so that *s changes only on success. */
    pc_scores r;
    memset(&r, 0, sizeof r);
    int seen = 0, rc = PC_OK, got;
    size_t seen_line[8] = {0};
    char *line = NULL, shown[200], shown2[200];
    size_t cap = 0, len = 0, lineno = 0;
    while ((got = pc_io_getline(fp, &line, &cap, &len)) == 1) {
        lineno++;
        if (memchr(line, '\0', len)) {
            pc_err_set(err, errlen, "%s: line %zu: contains a NUL byte (byte %zu)", path, lineno,
                        (size_t)((char *)memchr(line, '\0', len) - line) + 1);
            rc = PC_EPARSE;
            break;
        }
        while (len > 0 && (line[len - 1] == '\n' || line[len - 1] == '\r')) line[--len] = '\0';
        char *p = line;
        while (blank(*p)) p++;
        if (*p == '#' || *p == '\0') continue;
        char *name = p;
        p += strcspn(p, " \t");
        size_t nlen = (size_t)(p - name);
        while (blank(*p)) p++;
        if (*p == '\0') {
            pc_io_show(shown, sizeof shown, name, strlen(name));
            pc_err_set(err, errlen, "%s: line %zu: expected 'NAME VALUE', got '%s'", path, lineno,
                        shown);
            rc = PC_EPARSE;
            break;
        }
        name[nlen] = '\0';
        char *val = p, *end = p + strlen(p);
        while (end > val && blank(end[-1])) *--end = '\0';
        double v;
        if (pc_parse_double(val, &v) != PC_OK) {
            pc_io_show(shown, sizeof shown, name, nlen);
            pc_io_show(shown2, sizeof shown2, val, (size_t)(end - val));
            pc_err_set(err, errlen, "%s: line %zu: value of '%s' is not a finite number: '%s'",
                        path, lineno, shown, shown2);
            rc = PC_EPARSE;
            break;
        }
        for (int i = 0; i < 8; i++)
            if (strcmp(name, NAMES[i]) == 0) {
                if (seen & 1 << i) {
                    pc_err_set(err, errlen, "%s: line %zu: metric '%s' given again (first on "
                                "line %zu)", path, lineno, NAMES[i], seen_line[i]);
                    rc = PC_EPARSE;
                    break;
                }
                *field(&r, i) = v, seen |= 1 << i, seen_line[i] = lineno;
            }
        if (rc != PC_OK) break;
    }
    if (rc == PC_OK && got < 0) {
        rc = got;
        pc_err_set(err, errlen, "%s: %s", path, got == PC_ENOMEM ? "out of memory" : "read error");
    }
    free(line);
    if (rc == PC_OK && seen != 0xff) {
        for (int i = 0; i < 8; i++)
            if (!(seen & 1 << i)) {
                pc_err_set(err, errlen, "%s: metric '%s' is missing", path, NAMES[i]);
                break;
            }
        rc = PC_EINVAL;
    }
    if (rc == PC_OK) *s = r;
    return rc;
}
