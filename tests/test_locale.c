/* test_locale.c -- the library's numbers do not follow LC_NUMERIC: under a
 * comma-decimal locale (de_DE, built here by localedef into a temporary folder
 * named by LOCPATH, so that the machine need not have it installed) every
 * reader still parses "0.5", and the saved model, the metrics file, the report
 * macros and the messages still print "0.5"; the program's own locale is left
 * as it was.  If no comma-decimal locale can be built or found (no localedef,
 * no locale sources), one SKIP line says so and no check runs. */
#define _POSIX_C_SOURCE 200809L
#include "pc_err.h"
#include "pc_io.h"
#include "pc_model.h"
#include "pc_scores.h"
#include "pc_table.h"
#include "pc_test.h"
#include <locale.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static char dir[] = "/tmp/pc-test-locale-XXXXXX";

/* Build de_DE.UTF-8 into dir and select it; 1 on success, with the name used. */
static int comma_locale(const char **name)
{
    static const char *const installed[] = {"de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8", "fr_FR.utf8"};
    if (mkdtemp(dir)) {
        char cmd[512];
        snprintf(cmd, sizeof cmd, "localedef -i de_DE -f UTF-8 %s/de_DE.UTF-8 > /dev/null 2>&1", dir);
        if (system(cmd) == 0) {
            setenv("LOCPATH", dir, 1);
            if (setlocale(LC_ALL, "de_DE.UTF-8")) {
                *name = "de_DE.UTF-8 (built by localedef)";
                return 1;
            }
            unsetenv("LOCPATH");
        }
    }
    for (size_t i = 0; i < sizeof installed / sizeof installed[0]; i++)
        if (setlocale(LC_ALL, installed[i])) {
            *name = installed[i];
            return 1;
        }
    return 0;
}

static void cleanup(void)
{
    char cmd[512];
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    if (system(cmd) != 0) fprintf(stderr, "test_locale: could not remove %s\n", dir);
}

/* 1 if a digit, a comma and a digit follow each other in s: a decimal comma
 * (prose commas, "file, format", are followed by a blank). */
static int decimal_comma(const char *s)
{
    for (const char *p = strchr(s, ','); p; p = strchr(p + 1, ','))
        if (p > s && p[-1] >= '0' && p[-1] <= '9' && p[1] >= '0' && p[1] <= '9') return 1;
    return 0;
}

/* The whole of a temporary stream's text. */
static char *slurp(FILE *fp)
{
    long n = ftell(fp);
    char *s = malloc((size_t)n + 1);
    rewind(fp);
    if (s && fread(s, 1, (size_t)n, fp) != (size_t)n) n = 0;
    if (s) s[n] = '\0';
    return s;
}

int main(void)
{
    const char *name = NULL;
    if (!comma_locale(&name)) {
        printf("SKIP locale: no comma-decimal locale could be built (localedef -i de_DE needs the "
               "Debian package locales: make deps) or found\n");
        cleanup();
        return 0;
    }
    char buf[256];
    snprintf(buf, sizeof buf, "%.1f", 0.5);
    pc_test_ok(strcmp(buf, "0,5") == 0, "locale_comma_decimal_in_effect locale=%s printf=%s", name, buf);

    double v = 0.0;
    int rc = pc_parse_double("0.5", &v);
    pc_test_ok(rc == PC_OK && v == 0.5, "locale_parse_double_point rc=%d got=%.17g", rc, v);
    rc = pc_parse_double("-4.9940000000000001e-01", &v);
    pc_test_ok(rc == PC_OK && v == -0.4994, "locale_parse_double_exponent rc=%d got=%.17g", rc, v);
    pc_test_ok(pc_parse_double("0,5", &v) == PC_EPARSE, "locale_parse_double_comma_refused");

    /* a table */
    char path[300];
    snprintf(path, sizeof path, "%s/rec.tsv", dir);
    FILE *fp = fopen(path, "w");
    fputs("u\ty\n0.5\t-1.25e-3\n0.75\t2.5\n", fp);
    fclose(fp);
    pc_table t;
    char err[512];
    rc = pc_table_read(path, &t, err, sizeof err);
    pc_test_ok(rc == PC_OK && t.nrow == 2 && t.data[0] == 0.5 && t.data[1] == -1.25e-3 && t.data[2] == 0.75,
               "locale_table_read rc=%d %s", rc, rc ? err : "");
    if (rc == PC_OK) pc_table_free(&t);

    /* a saved model, written and read back */
    double w[4] = {-0.4994, 0.125, 1e-300, 3.5};
    pc_model m;
    memset(&m, 0, sizeof m);
    m.kind = PC_MODEL_ARX;
    pc_tdl_init(&m.tdl, 0, 1, 1);
    m.first_target = 1;
    strcpy(m.input_column, "u");
    strcpy(m.output_column, "y");
    m.su.min = -0.5, m.su.max = 0.5, m.sy.min = 60.25, m.sy.max = 120.5;
    m.n_param = 4;
    m.w = w;
    fp = tmpfile();
    rc = pc_model_write(fp, &m, "test_locale", NULL, 0);
    char *text = slurp(fp);
    fclose(fp);
    pc_test_ok(rc == PC_OK && text && strstr(text, "\n-0.4994") && strstr(text, "input_scale -0.5 0.5") &&
                   !decimal_comma(text),
               "locale_model_written_with_points rc=%d", rc);
    pc_model back;
    rc = text ? pc_model_parse(text, strlen(text), "model", &back, err, sizeof err) : PC_ENOMEM;
    pc_test_ok(rc == PC_OK && memcmp(back.w, w, sizeof w) == 0 && back.sy.max == 120.5,
               "locale_model_round_trip rc=%d %s", rc, rc ? err : "");
    if (rc == PC_OK) pc_model_free(&back);
    free(text);

    /* a metrics file */
    pc_scores s = {0.25, 0.5, 0.75, -0.125, 1.5, 2.5, 3.5, 4.5, 10, 20}, r;
    fp = tmpfile();
    pc_scores_write(fp, &s);
    text = slurp(fp);
    rewind(fp);
    rc = pc_scores_read_fp(fp, "scores", &r, err, sizeof err);
    fclose(fp);
    pc_test_ok(text && strstr(text, "train_rmse\t0.25") && !decimal_comma(text), "locale_scores_written_with_points");
    pc_test_ok(rc == PC_OK && r.test_r == -0.125 && r.test_b == 4.5, "locale_scores_round_trip rc=%d %s", rc,
               rc ? err : "");
    free(text);

    /* a report macro and a message */
    fp = tmpfile();
    pc_io_macrof(fp, "Val", "%.2f", 0.5);
    text = slurp(fp);
    fclose(fp);
    pc_test_ok(text && strcmp(text, "\\newcommand{\\Val}{0.50}\n") == 0, "locale_macro_with_point got=%s",
               text ? text : "");
    free(text);
    pc_err_set(err, sizeof err, "lambda %.3g", 0.5);
    pc_test_ok(strcmp(err, "lambda 0.5") == 0, "locale_message_with_point got=%s", err);

    /* key = value files */
    snprintf(path, sizeof path, "%s/kv.txt", dir);
    fp = fopen(path, "w");
    fputs("k0 = 1925.5\n", fp);
    fclose(fp);
    rc = pc_io_kv_get(path, "k0", &v, err, sizeof err);
    pc_test_ok(rc == PC_OK && v == 1925.5, "locale_kv_read rc=%d got=%.17g", rc, v);

    /* the program's own locale is as it was */
    snprintf(buf, sizeof buf, "%.1f", 0.5);
    pc_test_ok(strcmp(buf, "0,5") == 0, "locale_program_locale_untouched printf=%s", buf);
    cleanup();
    return pc_test_summary();
}
