/* test_io.c -- the strict readers of outside input, each refusal with its
 * exact one-line message: the table reader (BOM, NUL, CRLF, hexadecimal and
 * other non-decimals, subnormals, empty fields, field counts that change, a
 * header row or '#' line whose names do not match the data, read errors, a
 * 1-MiB line), the number parsers, the scores file (long lines, nan, inf,
 * trailing junk, a metric twice or missing), the "key = value" reader and the
 * simulator's parameter file (all or nothing). */
#define _POSIX_C_SOURCE 200809L
#include "pc_err.h"
#include "pc_io.h"
#include "pc_protocol.h"
#include "pc_sim.h"
#include "pc_table.h"
#include <math.h>
#include "pc_test.h"
#include <float.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static char dir[64];
static char path[128];

/* Write `n` bytes of `text` to DIR/name and return the path (static buffer). */
static const char *file_n(const char *name, const char *text, size_t n)
{
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *fp = fopen(path, "wb");
    if (!fp || fwrite(text, 1, n, fp) != n || fclose(fp) != 0) {
        printf("FAIL io_setup cannot write %s\n", path);
        exit(1);
    }
    return path;
}
static const char *file(const char *name, const char *text) { return file_n(name, text, strlen(text)); }

/* Check that reading `p` as a table fails with rc and the message
 * "<p>: <want>". */
static void table_refused(const char *name, const char *p, int want_rc, const char *want)
{
    pc_table t;
    char err[512] = "", full[512];
    int rc = pc_table_read(p, &t, err, sizeof err);
    snprintf(full, sizeof full, "%s: %s", p, want);
    pc_test_ok(rc == want_rc && strcmp(err, full) == 0 && t.nrow == 0 && !t.data,
               "table_%s rc=%d msg=\"%s\" want=\"%s\"", name, rc, err, full);
    pc_table_free(&t);
}

static void test_table(void)
{
    pc_table t;
    char err[512], want[512];
    const char *p;

    /* A UTF-8 byte-order mark is skipped, before a '#' line or a header row. */
    p = file("bom.tsv", "\xEF\xBB\xBF# a b\n1 2\n3 4\n");
    int rc = pc_table_read(p, &t, err, sizeof err);
    pc_test_ok(rc == PC_OK && t.nrow == 2 && t.ncol == 2 && t.names && strcmp(t.names[0], "a") == 0 &&
                   t.data[0] == 1 && t.data[3] == 4,
               "table_bom_skipped_comment_names rc=%d", rc);
    pc_table_free(&t);
    p = file("bom.csv", "\xEF\xBB\xBFu_mm,fc_N\r\n0.25,90.5\r\n");
    rc = pc_table_read(p, &t, err, sizeof err);
    pc_test_ok(rc == PC_OK && t.nrow == 1 && t.names && strcmp(t.names[0], "u_mm") == 0 &&
                   t.data[1] == 90.5,
               "table_bom_skipped_header_row_crlf rc=%d", rc);
    pc_table_free(&t);
    p = file("bom-data.tsv", "\xEF\xBB\xBF" "2.385 1\n");
    rc = pc_table_read(p, &t, err, sizeof err);
    pc_test_ok(rc == PC_OK && t.nrow == 1 && t.data[0] == 2.385, "table_bom_before_data rc=%d", rc);
    pc_table_free(&t);

    /* CRLF line ends. */
    p = file("crlf.tsv", "1\t2\r\n3\t4\r\n");
    rc = pc_table_read(p, &t, err, sizeof err);
    pc_test_ok(rc == PC_OK && t.nrow == 2 && t.ncol == 2 && t.data[1] == 2 && t.data[3] == 4,
               "table_crlf rc=%d", rc);
    pc_table_free(&t);

    /* An embedded NUL is refused, not silently cut ("1 2\0 3" is not two fields). */
    table_refused("nul_refused", file_n("nul.tsv", "1 2\0 3\n", 7), PC_EPARSE,
                  "line 1, column 2: contains a NUL byte (byte 4)");
    table_refused("nul_after_bom", file_n("nul-bom.tsv", "\xEF\xBB\xBF\0\n", 5), PC_EPARSE,
                  "line 1, column 1: contains a NUL byte (byte 4)");

    /* Numbers are finite decimals only. */
    table_refused("hex_refused", file("hex.tsv", "0x10 1\n"), PC_EPARSE,
                  "line 1, column 1: '0x10' is not a number");
    table_refused("inf_refused", file("inf.tsv", "1 inf\n"), PC_EPARSE,
                  "line 1, column 2: 'inf' is not a number");
    table_refused("nan_refused", file("nan.csv", "1,2\n3, nan\n"), PC_EPARSE,
                  "line 2, column 2: 'nan' is not a number");
    table_refused("na_refused", file("na.tsv", "1 2\n3 NA\n"), PC_EPARSE,
                  "line 2, column 2: 'NA' is not a number");
    table_refused("control_byte_shown", file("ctl.tsv", "1 2\x01\n"), PC_EPARSE,
                  "line 1, column 2: '2\\x01' is not a number");
    table_refused("empty_field_refused", file("empty.csv", "1,,3\n"), PC_EPARSE,
                  "line 1, column 2: empty field (missing value)");
    table_refused("no_data", file("nodata.tsv", "# only a comment\n\n"), PC_ESHORT, "no data rows");

    /* Subnormals are accepted as the nearest double; below half the
     * smallest subnormal, as zero. */
    p = file("subnormal.tsv", "4.9406564584124654e-324 2.2250738585072009e-308 1e-400\n");
    rc = pc_table_read(p, &t, err, sizeof err);
    pc_test_ok(rc == PC_OK && t.data[0] == DBL_TRUE_MIN && t.data[1] == strtod("2.2250738585072009e-308", NULL) &&
                   t.data[1] < DBL_MIN && t.data[2] == 0.0,
               "table_subnormals_accepted rc=%d", rc);
    pc_table_free(&t);

    /* A field count that changes names the line, the count it should have
     * and the first column in question. */
    table_refused("row_short", file("short.tsv", "1 2\n3\n"), PC_EPARSE,
                  "line 2, column 2: 1 field, expected 2 as on line 1 (a missing field)");
    table_refused("row_long", file("long.tsv", "# a b\n1 2\n\n3 4 5\n"), PC_EPARSE,
                  "line 4, column 3: 3 fields, expected 2 as on line 2 (an extra field)");

    /* A header row whose names do not match the data. */
    table_refused("header_more_names", file("hdr3.csv", "x,y,z\n1,2\n"), PC_EPARSE,
                  "line 2, column 3: the header row (line 1) has 3 names, the data 2 fields "
                  "(a name without data)");
    table_refused("header_fewer_names", file("hdr2.tsv", "x y\n1 2 3\n"), PC_EPARSE,
                  "line 2, column 3: the header row (line 1) has 2 names, the data 3 fields "
                  "(a field without a name)");
    table_refused("header_empty_name", file("hdr-empty.csv", "x,,z\n1,2,3\n"), PC_EPARSE,
                  "line 1, column 2: empty name in the header row");

    /* The last '#' line with another field count leaves the columns
     * unnamed, and asking for a name then says why. */
    p = file("comment-mismatch.tsv", "# program: x\n# t_s u_mm fc_N\n0 0.1\n0.01 0.2\n");
    rc = pc_table_read(p, &t, err, sizeof err);
    long c = pc_table_find(&t, p, "u_mm", err, sizeof err);
    snprintf(want, sizeof want, "%s: no column named 'u_mm': the columns are unnamed (the last '#' "
             "line before the data (line 2) has 3 fields, the data 2); give a header row or choose "
             "a column by number", p);
    pc_test_ok(rc == PC_OK && !t.names && c == -1 && strcmp(err, want) == 0,
               "table_comment_field_count_explained msg=\"%s\"", err);
    c = pc_table_find(&t, p, "2", err, sizeof err);
    pc_test_ok(c == 1, "table_column_by_number_when_unnamed got=%ld", c);
    c = pc_table_find(&t, p, "3", err, sizeof err);
    snprintf(want, sizeof want, "%s: no column 3 (the table has 2)", p);
    pc_test_ok(c == -1 && strcmp(err, want) == 0, "table_column_number_out_of_range msg=\"%s\"", err);
    pc_table_free(&t);
    p = file("named.tsv", "# a b\n1 2\n");
    pc_table_read(p, &t, err, sizeof err);
    c = pc_table_find(&t, p, "q", err, sizeof err);
    snprintf(want, sizeof want, "%s: no column named 'q' (columns: a, b)", p);
    pc_test_ok(c == -1 && strcmp(err, want) == 0, "table_missing_name_lists_columns msg=\"%s\"", err);
    pc_table_free(&t);

    /* A read error (a directory opens but cannot be read) is not an empty file. */
    snprintf(want, sizeof want, "%s", dir);
    table_refused("read_error", want, PC_EIO, "read error");
    snprintf(want, sizeof want, "%s/none.tsv", dir);
    table_refused("missing_file", want, PC_EIO, "cannot open: No such file or directory");
}

/* A 1-MiB line: read when it holds numbers, refused cleanly when one field of
 * it is not a number (a 1-MiB field cannot be a number of this grammar's
 * fields, which the reader caps at 511 bytes). */
static void test_long_lines(void)
{
    const size_t MiB = 1u << 20, per = 4; /* "1.5 " */
    char *text = malloc(2 * MiB + 64);
    if (!text) exit(1);
    size_t k = 0;
    for (int r = 0; r < 2; r++) {
        for (size_t i = 0; i < MiB / per; i++) memcpy(text + k, "1.5 ", per), k += per;
        text[k - 1] = '\n';
    }
    pc_table t;
    char err[512];
    const char *p = file_n("wide.tsv", text, k);
    int rc = pc_table_read(p, &t, err, sizeof err);
    pc_test_ok(rc == PC_OK && t.nrow == 2 && t.ncol == MiB / per && t.data[t.ncol * 2 - 1] == 1.5,
               "table_1MiB_line_of_numbers_read rc=%d ncol=%zu", rc, t.ncol);
    pc_table_free(&t);
    /* (after a data row, so that the line is not taken for a header row) */
    memcpy(text, "1\n", 2), k = 2;
    for (size_t i = 0; i < MiB; i++) text[k++] = '7';
    text[k++] = '\n';
    p = file_n("longfield.tsv", text, k);
    table_refused("1MiB_field_refused", p, PC_EPARSE,
                  "line 2, column 1: '7777777777777777777777777777777777777777...' is not a number");
    /* A 1-MiB comment line before the data is skipped whole. */
    k = 0;
    text[k++] = '#';
    for (size_t i = 0; i < MiB; i++) text[k++] = 'c';
    memcpy(text + k, "\n2.385\n", 7), k += 7;
    p = file_n("longcomment.tsv", text, k);
    rc = pc_table_read(p, &t, err, sizeof err);
    pc_test_ok(rc == PC_OK && t.nrow == 1 && t.data[0] == 2.385 && t.line[0] == 2,
               "table_1MiB_comment_skipped rc=%d", rc);
    pc_table_free(&t);
    /* The same for a scores file: one metric on a 1-MiB line. */
    k = 0;
    memcpy(text, "train_rmse", 10), k = 10;
    for (size_t i = 0; i < MiB; i++) text[k++] = ' ';
    const char *rest = "0.0412\ntest_rmse 0.0523\ntrain_r 0.93\ntest_r 0.88\ntrain_a 0.86\n"
                       "train_b 0.07\ntest_a 0.8\ntest_b 0.1\n";
    memcpy(text + k, rest, strlen(rest)), k += strlen(rest);
    p = file_n("long-metrics.tsv", text, k);
    pc_scores s;
    rc = pc_scores_read(p, &s, err, sizeof err);
    pc_test_ok(rc == PC_OK && s.train_rmse == 0.0412 && s.test_b == 0.1,
               "scores_1MiB_line_read rc=%d", rc);
    free(text);
}

static void test_numbers(void)
{
    double v = 2.385;
    const char *bad[] = {"0x10", "0X1p3", " 1", "1 ", "\t1", "1\n", "inf", "-inf", "nan",
                         "infinity", "1e999", "-1e400", "", "+", ".", "e5", "1e", "1e+", "1,5",
                         "1.5.2", "--1", "1d0"};
    int ok = 1;
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
        if (pc_parse_double(bad[i], &v) != PC_EPARSE) {
            ok = 0;
            printf("FAIL parse_double_refuses '%s'\n", bad[i]);
        }
    pc_test_ok(ok && v == 2.385, "parse_double_refuses_non_decimals n=%zu value_untouched=%d",
               sizeof bad / sizeof bad[0], v == 2.385);
    pc_test_ok(pc_parse_double("4.9406564584124654e-324", &v) == PC_OK && v == DBL_TRUE_MIN,
               "parse_double_smallest_subnormal");
    pc_test_ok(pc_parse_double("1e-310", &v) == PC_OK && v > 0 && v < DBL_MIN,
               "parse_double_subnormal got=%g", v);
    pc_test_ok(pc_parse_double("-1e-400", &v) == PC_OK && v == 0.0 && signbit(v),
               "parse_double_underflow_to_signed_zero");
    pc_test_ok(pc_parse_double("1.7976931348623157e308", &v) == PC_OK && v == DBL_MAX,
               "parse_double_largest");
    pc_test_ok(pc_parse_double(".5", &v) == PC_OK && v == 0.5 && pc_parse_double("5.", &v) == PC_OK &&
                   v == 5.0 && pc_parse_double("+2.385E+0", &v) == PC_OK && v == 2.385,
               "parse_double_forms");
    uint64_t u = 7;
    pc_test_ok(pc_parse_u64("18446744073709551615", &u) == PC_OK && u == UINT64_MAX,
               "parse_u64_max");
    u = 7;
    pc_test_ok(pc_parse_u64("18446744073709551616", &u) == PC_EPARSE && u == 7, "parse_u64_overflow");
    pc_test_ok(pc_parse_u64("+5", &u) == PC_EPARSE && pc_parse_u64(" 5", &u) == PC_EPARSE &&
                   pc_parse_u64("5 ", &u) == PC_EPARSE && pc_parse_u64("0x5", &u) == PC_EPARSE &&
                   pc_parse_u64("", &u) == PC_EPARSE,
               "parse_u64_refuses_non_digits");
}

static const char *METRICS = "# n_train_targets = 1255\n# metric\tvalue\ntrain_rmse\t0.0412\n"
                             "test_rmse\t0.0523\ntrain_r\t0.93\ntest_r\t0.88\ntrain_a\t0.86\n"
                             "train_b\t0.07\ntest_a\t0.8\ntest_b\t0.1\n";

/* Replace the first `from` in METRICS by `to`. */
static const char *metrics_with(const char *from, const char *to)
{
    static char buf[1024];
    const char *at = strstr(METRICS, from);
    snprintf(buf, sizeof buf, "%.*s%s%s", (int)(at - METRICS), METRICS, to, at + strlen(from));
    return buf;
}

static void scores_refused(const char *name, const char *text, size_t n, int want_rc, const char *want)
{
    const char *p = file_n(name, text, n);
    pc_scores s;
    memset(&s, 0, sizeof s);
    s.test_r = 2.385;
    char err[512] = "", full[512];
    int rc = pc_scores_read(p, &s, err, sizeof err);
    snprintf(full, sizeof full, "%s: %s", p, want);
    pc_test_ok(rc == want_rc && strcmp(err, full) == 0 && s.test_r == 2.385 && s.train_rmse == 0,
               "scores_%s rc=%d msg=\"%s\" want=\"%s\"", name, rc, err, full);
}

static void test_scores(void)
{
    pc_scores s;
    char err[512];
    const char *p = file("metrics.tsv", METRICS);
    int rc = pc_scores_read(p, &s, err, sizeof err);
    pc_test_ok(rc == PC_OK && s.train_rmse == 0.0412 && s.test_r == 0.88 && s.test_b == 0.1,
               "scores_read_ok rc=%d", rc);
    /* A line longer than 255 bytes is one line, not two. */
    char longline[600];
    snprintf(longline, sizeof longline, "train_rmse%300s0.0412", "");
    p = file("long.tsv", metrics_with("train_rmse\t0.0412", longline));
    rc = pc_scores_read(p, &s, err, sizeof err);
    pc_test_ok(rc == PC_OK && s.train_rmse == 0.0412, "scores_line_over_255_bytes rc=%d", rc);
    char longcomment[400];
    memset(longcomment, 'x', sizeof longcomment - 1);
    longcomment[0] = '#', longcomment[sizeof longcomment - 1] = '\0';
    p = file("longc.tsv", metrics_with("# metric\tvalue", longcomment));
    rc = pc_scores_read(p, &s, err, sizeof err);
    pc_test_ok(rc == PC_OK, "scores_comment_over_255_bytes rc=%d", rc);

    const char *t;
    t = metrics_with("0.0523", "nan");
    scores_refused("nan_refused", t, strlen(t), PC_EPARSE,
                   "line 4: value of 'test_rmse' is not a finite number: 'nan'");
    t = metrics_with("0.0523", "-inf");
    scores_refused("inf_refused", t, strlen(t), PC_EPARSE,
                   "line 4: value of 'test_rmse' is not a finite number: '-inf'");
    t = metrics_with("0.0523", "0.0523 x");
    scores_refused("trailing_junk_refused", t, strlen(t), PC_EPARSE,
                   "line 4: value of 'test_rmse' is not a finite number: '0.0523 x'");
    t = metrics_with("0.0523", "0x1p-4");
    scores_refused("hex_refused", t, strlen(t), PC_EPARSE,
                   "line 4: value of 'test_rmse' is not a finite number: '0x1p-4'");
    t = metrics_with("test_rmse\t0.0523", "test_rmse");
    scores_refused("no_value", t, strlen(t), PC_EPARSE, "line 4: expected 'NAME VALUE', got 'test_rmse'");
    t = metrics_with("test_b\t0.1\n", "test_b\t0.1\ntest_r\t0.5\n");
    scores_refused("metric_twice", t, strlen(t), PC_EPARSE,
                   "line 11: metric 'test_r' given again (first on line 6)");
    t = metrics_with("test_b\t0.1\n", "");
    scores_refused("metric_missing", t, strlen(t), PC_EINVAL, "metric 'test_b' is missing");
    char nul[1024];
    snprintf(nul, sizeof nul, "%s", METRICS);
    char *at = strstr(nul, "0.93");
    at[1] = '\0';
    scores_refused("nul_refused", nul, strlen(METRICS), PC_EPARSE, "line 5: contains a NUL byte (byte 10)");
    snprintf(path, sizeof path, "%s", dir);
    rc = pc_scores_read(path, &s, err, sizeof err);
    pc_test_ok(rc == PC_EIO && strstr(err, "read error"), "scores_read_error msg=\"%s\"", err);
}

static void test_kv_and_params(void)
{
    char err[512], want[512];
    double v = 2.385;
    const char *p = file("chosen.txt", "# chosen\nnarx_gamma = 0.1\r\n  narx_eta=0.0125   # why\n");
    pc_test_ok(pc_io_kv_get(p, "narx_eta", &v, err, sizeof err) == PC_OK && v == 0.0125, "kv_get_ok");
    pc_test_ok(pc_io_kv_get(p, "narx_gamma", &v, err, sizeof err) == PC_OK && v == 0.1, "kv_get_crlf");
    v = 2.385;
    int rc = pc_io_kv_get(p, "bp_window", &v, err, sizeof err);
    snprintf(want, sizeof want, "%s: no key 'bp_window'", p);
    pc_test_ok(rc == PC_EINVAL && strcmp(err, want) == 0 && v == 2.385, "kv_get_absent msg=\"%s\"", err);
    p = file("badkv.txt", "narx_eta = 0x10\n");
    rc = pc_io_kv_get(p, "narx_eta", &v, err, sizeof err);
    snprintf(want, sizeof want, "%s: line 1: value of 'narx_eta' is not a number: '0x10'", p);
    pc_test_ok(rc == PC_EPARSE && strcmp(err, want) == 0 && v == 2.385, "kv_get_hex_refused msg=\"%s\"", err);
    p = file_n("nulkv.txt", "a = 1\nnarx_eta = 1\0 2\n", 22);
    rc = pc_io_kv_get(p, "narx_eta", &v, err, sizeof err);
    snprintf(want, sizeof want, "%s: line 2: contains a NUL byte", p);
    pc_test_ok(rc == PC_EPARSE && strcmp(err, want) == 0, "kv_get_nul_refused msg=\"%s\"", err);

    pc_sim_params q, d;
    pc_sim_params_default(&d);
    q = d;
    p = file("ok.par", "# model\nk0 = 2000\r\nm1 = 5.5 # comment\n\nspeed_kmh = 300\n");
    rc = pc_sim_params_read(p, &q, err, sizeof err);
    pc_test_ok(rc == PC_OK && q.k0 == 2000 && q.m1 == 5.5 && q.v_kmh == 300 && q.m2 == d.m2,
               "params_read_ok rc=%d", rc);
    q = d;
    p = file("unknown.par", "k0 = 2000\nmq = 3\n");
    rc = pc_sim_params_read(p, &q, err, sizeof err);
    snprintf(want, sizeof want, "%s: line 2: unknown parameter 'mq'", p);
    pc_test_ok(rc == PC_EINVAL && strcmp(err, want) == 0 && memcmp(&q, &d, sizeof q) == 0,
               "params_all_or_nothing msg=\"%s\" k0=%g", err, q.k0);
    p = file("bad.par", "k0 = 0x7d0\n");
    rc = pc_sim_params_read(p, &q, err, sizeof err);
    snprintf(want, sizeof want, "%s: line 1: '0x7d0' is not a number", p);
    pc_test_ok(rc == PC_EPARSE && strcmp(err, want) == 0, "params_hex_refused msg=\"%s\"", err);
    p = file("noeq.par", "k0 2000\n");
    rc = pc_sim_params_read(p, &q, err, sizeof err);
    snprintf(want, sizeof want, "%s: line 1: expected 'name = value'", p);
    pc_test_ok(rc == PC_EPARSE && strcmp(err, want) == 0, "params_no_equals msg=\"%s\"", err);
    p = file_n("nul.par", "k0 = 20\0 00\n", 12);
    rc = pc_sim_params_read(p, &q, err, sizeof err);
    snprintf(want, sizeof want, "%s: line 1: contains a NUL byte (byte 8)", p);
    pc_test_ok(rc == PC_EPARSE && strcmp(err, want) == 0, "params_nul_refused msg=\"%s\"", err);
    snprintf(path, sizeof path, "%s/none.par", dir);
    rc = pc_sim_params_read(path, &q, err, sizeof err);
    snprintf(want, sizeof want, "%s: cannot open parameter file: No such file or directory", path);
    pc_test_ok(rc == PC_EIO && strcmp(err, want) == 0, "params_missing_file msg=\"%s\"", err);
}

/* pc_table_read_columns: only the columns asked for are checked. */
static void columns_refused(const char *name, const char *p, const char *const *specs, size_t n,
                            int want_rc, const char *want)
{
    pc_table t;
    char err[1024] = "", full[1024];
    int rc = pc_table_read_columns(p, specs, n, 0, &t, err, sizeof err);
    snprintf(full, sizeof full, "%s: %s", p, want);
    pc_test_ok(rc == want_rc && strcmp(err, full) == 0 && t.nrow == 0 && !t.data,
               "table_columns_%s rc=%d msg=\"%s\" want=\"%s\"", name, rc, err, full);
    pc_table_free(&t);
}

static void test_table_columns(void)
{
    pc_table t;
    char err[1024];
    /* A benchmark CSV as shipped: a trailing comma (an empty, unnamed last
     * column) and a sample-time column filled on its first row only. */
    const char *p = file("bench.csv", "uEst,yEst,uVal,yVal,Ts,\n1,2,3,4,0.01,\n5,6,7,8,,\n9,10,11,12,,\n");
    const char *val[2] = {"uVal", "yVal"};
    int rc = pc_table_read_columns(p, val, 2, 0, &t, err, sizeof err);
    pc_test_ok(rc == PC_OK && t.nrow == 3 && t.ncol == 2 && t.ncol_file == 6 && t.col[0] == 2 &&
                   t.col[1] == 3 && t.data[0] == 3 && t.data[5] == 12 && t.names &&
                   !strcmp(t.names[1], "yVal") && t.line[2] == 4,
               "table_columns_trailing_comma_and_sparse_column rc=%d %s", rc, rc ? err : "");
    pc_table_free(&t);
    rc = pc_table_read(p, &t, err, sizeof err);
    pc_test_ok(rc == PC_EPARSE && strstr(err, "line 1, column 6: empty name in the header row"),
               "table_whole_read_still_strict msg=\"%s\"", err);
    pc_table_free(&t);
    const char *by_number[2] = {"1", "4"};
    rc = pc_table_read_columns(p, by_number, 2, 0, &t, err, sizeof err);
    pc_test_ok(rc == PC_OK && t.data[1] == 4 && t.data[4] == 9, "table_columns_by_number rc=%d", rc);
    pc_table_free(&t);
    /* A text column that is not asked for is not read. */
    p = file("text.tsv", "t u y\nmon 1 2\ntue 3 4\n");
    const char *uy[2] = {"u", "y"};
    rc = pc_table_read_columns(p, uy, 2, 0, &t, err, sizeof err);
    pc_test_ok(rc == PC_OK && t.nrow == 2 && t.data[3] == 4, "table_columns_text_column_skipped rc=%d", rc);
    pc_table_free(&t);
    /* An optional column that is absent: NAN, PC_TABLE_ABSENT. */
    const char *uz[2] = {"u", "z"};
    rc = pc_table_read_columns(p, uz, 2, 2u, &t, err, sizeof err);
    pc_test_ok(rc == PC_OK && t.col[1] == PC_TABLE_ABSENT && isnan(t.data[1]) && t.data[2] == 3,
               "table_columns_optional_absent rc=%d", rc);
    pc_table_free(&t);
    columns_refused("required_absent", p, uz, 2, PC_EINVAL, "no column named 'z' (columns: t, u, y)");
    /* Semicolons: a delimiter of their own when line 1 has no comma. */
    p = file("semi.csv", "u;y\n0.5;1.5\n-0.25;2\n");
    rc = pc_table_read_columns(p, uy, 2, 0, &t, err, sizeof err);
    pc_test_ok(rc == PC_OK && t.data[2] == -0.25 && t.data[3] == 2, "table_columns_semicolons rc=%d", rc);
    pc_table_free(&t);
    /* The delimiter hints. */
    columns_refused("decimal_comma_hint", file("euro.csv", "u;y\n0,5;1\n"), uy, 2, PC_EPARSE,
                    "line 2, column 1: '0,5' is not a number (a decimal comma? the file is "
                    "';'-separated, and numbers take '.' as the decimal point)");
    columns_refused("semicolon_in_csv_hint", file("mixed.csv", "u,y\n1;2,3\n"), uy, 2, PC_EPARSE,
                    "line 2, column 1: '1;2' is not a number (it holds ';': the file is read as "
                    "','-separated because line 1, its first, has a ','; a ';'-separated file "
                    "must have no ',' on its first line)");
    columns_refused("comma_in_blanks_hint", file("mixed.txt", "u y\n1,5 2\n"), uy, 2, PC_EPARSE,
                    "line 2, column 1: '1,5' is not a number (it holds ',': the file is read as "
                    "blank-separated because line 1, its first, has no ',' or ';')");
    columns_refused("count_hint", file("mixed2.txt", "u y\n1;2\n"), uy, 2, PC_EPARSE,
                    "line 2, column 2: the header row (line 1) has 2 names, the data 1 field (a "
                    "name without data; the line holds ';', but the file is read as "
                    "blank-separated, as decided by line 1, its first)");
    /* Asked-for columns are checked: a missing value, an empty name. */
    columns_refused("missing_value_in_asked_column", file("gap.csv", "u,y,z\n1,,3\n"), uy, 2,
                    PC_EPARSE, "line 2, column 2: empty field (missing value)");
    const char *second[1] = {"2"};
    columns_refused("empty_name_of_asked_column", file("noname.csv", "a,,c\n1,2,3\n"), second, 1,
                    PC_EPARSE, "line 1, column 2: empty name in the header row");
    /* A file without the column is read whole, so that its first problem is
     * named as well (it may be the wrong file). */
    columns_refused("absent_and_malformed", file("bad.tsv", "# a\tb\n1\t2\n2\tx\n"), uy, 2,
                    PC_EINVAL, "no column named 'u' (columns: a, b); and line 3, column 2: 'x' is "
                    "not a number");
    const char *empty[1] = {""};
    rc = pc_table_read_columns(p, empty, 1, 0, &t, err, sizeof err);
    pc_test_ok(rc == PC_EINVAL && t.nrow == 0, "table_columns_empty_spec_refused rc=%d", rc);
}

int main(void)
{
    snprintf(dir, sizeof dir, "/tmp/pc-test-io-XXXXXX");
    if (!mkdtemp(dir)) return 1;
    test_table();
    test_table_columns();
    test_long_lines();
    test_numbers();
    test_scores();
    test_kv_and_params();
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0) printf("FAIL io_cleanup\n");
    return pc_test_summary();
}
