/* test_model.c -- the saved-model format (pc_model.h): a written model reads
 * back bit for bit for every kind, the checksum is POSIX cksum's, and every
 * refusal of the strict reader (truncated, edited, wrong version, wrong kind,
 * sizes that do not fit, NUL, trailing lines) is one message naming the
 * problem; and the measured-record helpers of pc_records.h. */
#define _POSIX_C_SOURCE 200809L
#include "pc_elman.h"
#include "pc_err.h"
#include "pc_model.h"
#include "pc_narx.h"
#include "pc_records.h"
#include "pc_rng.h"
#include "pc_test.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* A model of `kind` with parameters that %.6g would not round-trip. */
static void make(pc_model *m, int kind, double *w)
{
    memset(m, 0, sizeof *m);
    m->kind = kind;
    size_t R = 3, Q = 2, H = 2;
    if (kind == PC_MODEL_BP) Q = 0;
    if (kind == PC_MODEL_ELMAN) R = 0, Q = 0;
    pc_tdl_init(&m->tdl, 0, R, Q);
    m->n_hid = kind == PC_MODEL_ARX ? 0 : H;
    m->lambda = kind == PC_MODEL_ARX ? 0.0 : 2.0;
    m->first_target = R > Q ? R : Q;
    strcpy(m->input_column, "u_mm");
    strcpy(m->output_column, "Force (N) \xc2\xb5");
    m->su.min = -0.49998238412, m->su.max = 0.1 + 0.2;
    m->sy.min = 60.123456789012345, m->sy.max = 1e308 * 1.7;
    m->n_param = pc_model_nparam(kind, &m->tdl, m->n_hid);
    const double special[] = {0.1, -0.0, 4.9406564584124654e-324, 2.2250738585072009e-308,
                              1.7976931348623157e308, -3.141592653589793, 1.0 / 3.0, 2.385e-17};
    for (size_t p = 0; p < m->n_param; p++)
        w[p] = special[p % 8] * (p < 8 ? 1.0 : 1.0 - 1e-15 * (double)p);
    m->w = w;
}

/* The model written to a string (caller frees). */
static char *write_str(const pc_model *m, size_t *len)
{
    char *buf = NULL;
    FILE *ms = open_memstream(&buf, len);
    const char *notes[1] = {"test model"};
    int rc = pc_model_write(ms, m, "test_model", notes, 1);
    fclose(ms);
    if (rc) { free(buf); return NULL; }
    return buf;
}

/* Replace the checksum line of buf[0..len) with a correct one (the way a
 * deliberately edited file passes the checksum and meets the field checks). */
static char *rechecksum(const char *buf, size_t len, size_t *outlen)
{
    size_t last = len - 1;
    while (last > 0 && buf[last - 1] != '\n') last--;
    char *o = malloc(last + 64);
    memcpy(o, buf, last);
    *outlen = last + (size_t)sprintf(o + last, "checksum %lu %zu\n", pc_model_cksum(buf, last), last);
    return o;
}

/* Parse and expect refusal `code` with `want` in the message. */
static void refuse(const char *name, const char *buf, size_t len, int code, const char *want)
{
    pc_model m;
    char err[512] = "";
    int rc = pc_model_parse(buf, len, "F", &m, err, sizeof err);
    pc_test_ok(rc == code && strstr(err, want) && m.w == NULL && strchr(err, '\n') == NULL,
               "model_refuses_%s rc=%d msg=%s", name, rc, err);
}

/* buf with the first occurrence of `from` replaced by `to`, checksum redone. */
static char *edit(const char *buf, size_t len, const char *from, const char *to, size_t *olen)
{
    const char *at = strstr(buf, from);
    if (!at) return NULL;
    size_t pre = (size_t)(at - buf), fl = strlen(from), tl = strlen(to);
    char *e = malloc(len - fl + tl + 1);
    memcpy(e, buf, pre);
    memcpy(e + pre, to, tl);
    memcpy(e + pre + tl, at + fl, len - pre - fl);
    size_t el = len - fl + tl;
    e[el] = '\0';
    char *r = rechecksum(e, el, olen);
    free(e);
    return r;
}

static void test_roundtrip(void)
{
    static const char *const kinds[] = {"", "narx", "arx", "bp", "elman"};
    for (int k = PC_MODEL_NARX; k <= PC_MODEL_ELMAN; k++) {
        double w[64];
        pc_model m, r;
        make(&m, k, w);
        size_t len;
        char *buf = write_str(&m, &len);
        char err[512] = "";
        int rc = buf ? pc_model_parse(buf, len, "mem", &r, err, sizeof err) : -99;
        int same = rc == PC_OK && r.kind == k && r.n_param == m.n_param &&
                   memcmp(r.w, w, m.n_param * sizeof *w) == 0 && signbit(r.w[1]) &&
                   r.tdl.in_last == m.tdl.in_last && r.tdl.fb_last == m.tdl.fb_last &&
                   r.n_hid == m.n_hid && r.lambda == m.lambda && r.first_target == m.first_target &&
                   r.su.min == m.su.min && r.su.max == m.su.max && r.sy.min == m.sy.min &&
                   r.sy.max == m.sy.max && !strcmp(r.input_column, m.input_column) &&
                   !strcmp(r.output_column, m.output_column);
        pc_test_ok(same, "model_roundtrip_bitwise_%s rc=%d %s", kinds[k], rc, err);
        pc_model_free(&r);
        free(buf);
    }
}

static void test_refusals(void)
{
    double w[64];
    pc_model m;
    make(&m, PC_MODEL_NARX, w);
    size_t len, el;
    char *buf = write_str(&m, &len);
    /* the checksum is POSIX cksum's: "hello\n" -> 3015617425 */
    pc_test_ok(pc_model_cksum("hello\n", 6) == 3015617425ul, "model_cksum_is_posix_cksum");
    refuse("empty", "", 0, PC_EPARSE, "empty file");
    refuse("not_a_model", "# t_s\tu\n0\t1\n", 12, PC_EPARSE, "line 2: not a pcfit model file");
    refuse("truncated_no_newline", buf, len - 1, PC_EPARSE, "truncated: the last line has no newline");
    /* cut after a whole parameter line */
    size_t cut = len - 1;
    while (buf[cut - 1] != '\n') cut--;
    cut--;
    while (buf[cut - 1] != '\n') cut--;
    refuse("truncated_lines", buf, cut, PC_EPARSE, "the last line is not 'checksum CRC LENGTH'");
    char *e = malloc(len);
    memcpy(e, buf, len);
    char *p = strstr(e, "\nparameters ");
    p = strchr(p + 1, '\n') + 1; /* first parameter line */
    *p = *p == '1' ? '2' : '1';
    refuse("edited_parameter", e, len, PC_EPARSE, "checksum mismatch");
    free(e);
    char *v = edit(buf, len, "pcmodel 1", "pcmodel 2", &el);
    refuse("wrong_version", v, el, PC_EPARSE, "model format version 2; this program reads version 1");
    free(v);
    v = edit(buf, len, "kind narx", "kind svm", &el);
    refuse("wrong_kind", v, el, PC_EPARSE, "unknown model kind 'svm'");
    free(v);
    v = edit(buf, len, "kind narx", "kind elman", &el);
    refuse("kind_shape_mismatch", v, el, PC_EPARSE, "do not fit a model of kind elman");
    free(v);
    v = edit(buf, len, "parameters 17", "parameters 18", &el);
    refuse("parameter_count", v, el, PC_EPARSE, "has 17 parameters, not 18");
    free(v);
    v = edit(buf, len, "hidden 2", "hidden 999999", &el);
    refuse("huge_model_short_file", v, el, PC_EPARSE, "has 7999993 parameters, not 17");
    free(v);
    v = edit(buf, len, "lambda 2", "lambda nan", &el);
    refuse("nan_lambda", v, el, PC_EPARSE, "lambda 'nan' is not a number");
    free(v);
    v = edit(buf, len, "lambda 2", "lambda -2", &el);
    refuse("negative_lambda", v, el, PC_EINVAL, "lambda -2 is not valid");
    free(v);
    v = edit(buf, len, "first_target 4", "first_target 2", &el);
    refuse("first_target_before_delays", v, el, PC_EINVAL, "first target 2 precedes the largest delay 3");
    free(v);
    v = edit(buf, len, "input_scale -", "input_scale 9", &el);
    refuse("scale_min_not_below_max", v, el, PC_EPARSE, "is not MIN MAX with MIN < MAX");
    free(v);
    v = edit(buf, len, "\nkind narx", "\nkind  narx", &el);
    refuse("double_blank", v, el, PC_EPARSE, "expected 'kind' with 1 value");
    free(v);
    v = edit(buf, len, "\nzero_input 0", "", &el);
    refuse("missing_key", v, el, PC_EPARSE, "expected 'zero_input' with 1 value, found 'input_column u_mm'");
    free(v);
    v = edit(buf, len, "\n0.10000000000000001\n", "\n0x10\n", &el);
    refuse("hex_parameter", v, el, PC_EPARSE, "parameter 1 '0x10' is not a number");
    free(v);
    /* an extra line before the checksum */
    size_t last = len - 1;
    while (buf[last - 1] != '\n') last--;
    char *x = malloc(len + 8);
    memcpy(x, buf, last);
    memcpy(x + last, "0.5\n", 4);
    char *xr = rechecksum(x, last + 4 + 1, &el); /* +1: any byte, replaced */
    refuse("extra_line", xr, el, PC_EPARSE, "a line after the 17 parameters");
    free(x), free(xr);
    /* a NUL byte anywhere */
    char *z = malloc(len);
    memcpy(z, buf, len);
    z[10] = '\0';
    refuse("nul_byte", z, len, PC_EPARSE, "contains a NUL byte");
    free(z);
    /* the message never carries a raw control byte: a CRLF file is named as
     * such, an escape sequence in a token is shown as \xHH */
    char *crlf = malloc(2 * len);
    size_t cl = 0;
    for (size_t i = 0; i < len; i++) {
        if (buf[i] == '\n') crlf[cl++] = '\r';
        crlf[cl++] = buf[i];
    }
    refuse("crlf_line_ends", crlf, cl, PC_EPARSE, "line 1: ends in CR LF");
    free(crlf);
    v = edit(buf, len, "kind narx", "kind \x1b[31mnarx", &el);
    refuse("escape_sequence_shown", v, el, PC_EPARSE, "unknown model kind '\\x1B[31mnarx'");
    free(v);
    {
        pc_model mm;
        char err[512] = "";
        v = edit(buf, len, "kind narx", "kind \x1b[31mnarx", &el);
        pc_model_parse(v, el, "F", &mm, err, sizeof err);
        int raw = 0;
        for (const char *q = err; *q; q++) raw |= (unsigned char)*q < 0x20 || *q == 0x7f;
        pc_test_ok(!raw, "model_message_has_no_control_bytes msg=%s", err);
        free(v);
    }
    /* a hand edit that breaks a line, the checksum left as it was: the line's
     * error and the checksum's, in one line */
    char *h = malloc(len + 8);
    memcpy(h, buf, len);
    char *lam = strstr(h, "\nlambda 2\n");
    lam[8] = 'x';
    refuse("hand_edit_named_by_line", h, len, PC_EPARSE, "lambda 'x' is not a number; and checksum mismatch");
    free(h);
    /* a line after the checksum line: the checksum is no longer the last line */
    char *t = malloc(len + 8);
    memcpy(t, buf, len);
    memcpy(t + len, "# x\n", 4);
    refuse("line_after_checksum", t, len + 4, PC_EPARSE, "the last line is not 'checksum");
    free(t);
    /* the writer refuses an invalid model */
    m.lambda = NAN;
    size_t l2;
    pc_test_ok(write_str(&m, &l2) == NULL, "model_write_refuses_invalid");
    m.lambda = 2.0;
    m.w[3] = INFINITY;
    pc_test_ok(write_str(&m, &l2) == NULL, "model_write_refuses_nonfinite_parameter");
    free(buf);
    /* the file reader */
    pc_model r;
    char err[512];
    pc_test_ok(pc_model_read("/nonexistent/model.txt", &r, err, sizeof err) == PC_EIO &&
                   strstr(err, "cannot open"), "model_read_err_missing_file");
}

static void test_records(void)
{
    char path[] = "/tmp/test_model_rec_XXXXXX";
    int fd = mkstemp(path);
    FILE *fp = fdopen(fd, "w");
    fputs("\xEF\xBB\xBFtime,u,y\r\n0,1.5,10\r\n1,2.5,30\r\n2,-0.5,20\r\n3,0.5,40\r\n", fp);
    fclose(fp);
    pc_record r;
    char err[512] = "";
    int rc = pc_record_read(path, "u", "3", &r, err, sizeof err);
    pc_test_ok(rc == PC_OK && r.n == 4 && r.u[2] == -0.5 && r.y[3] == 40 && r.line[0] == 2 &&
                   !strcmp(r.uname, "u") && !strcmp(r.yname, "y"),
               "record_read_csv_bom_crlf_header %s", err);
    pc_minmax su, sy;
    int which;
    double value;
    size_t use[1] = {2};
    rc = pc_records_scaling(&r, use, 1, 0, &su, &sy, &which, &value);
    pc_test_ok(rc == PC_OK, "records_scaling_on_part_rc");
    pc_test_abs(su.min, 1.5, 0.0, "records_scaling_on_part_input_min");
    pc_test_abs(su.max, 2.5, 0.0, "records_scaling_on_part_input_max");
    pc_test_range(sy.min, 10.0, 10.0, "records_scaling_on_part_output_min");
    pc_test_rel(sy.max, 30.0, 0.0, "records_scaling_on_part_output_max");
    pc_test_ok(pc_records_outside(&su, r.u, 4) == 2 && pc_records_outside(&sy, r.y, 4) == 1,
               "records_outside_counts");
    use[0] = 1;
    rc = pc_records_scaling(&r, use, 1, 0, &su, &sy, &which, &value);
    pc_test_ok(rc == PC_ENUMERIC && which == PC_RECORDS_INPUT && value == 1.5, "records_constant_input");
    rc = pc_records_scaling(&r, use, 1, 1, &su, &sy, &which, &value);
    pc_test_ok(rc == PC_ENUMERIC && which == PC_RECORDS_OUTPUT && su.min == 1.5 && su.max == 3.0,
               "records_constant_input_allowed_output_refused");
    pc_record_free(&r);
    rc = pc_record_read(path, "force", "y", &r, err, sizeof err);
    pc_test_ok(rc == PC_EINVAL && strstr(err, "no column named 'force' (columns: time, u, y)"),
               "record_read_err_missing_column msg=%s", err);
    remove(path);
}

/* Mutated files (bytes flipped, deleted, inserted, cut; half of them with a
 * repaired checksum so that the field parser is reached): every parse ends in
 * a valid model or one message line, never a crash (run under SAN=1 this is
 * the sanitizer's check too).  MUTATIONS is enough to reach every refusal. */
#define MUTATIONS 4000
static void test_mutations(void)
{
    double w[64];
    pc_model m;
    make(&m, PC_MODEL_NARX, w);
    size_t len;
    char *buf = write_str(&m, &len);
    pc_rng rng;
    pc_rng_seed(&rng, 2385);
    size_t ok = 0, refused = 0, bad = 0;
    for (int i = 0; i < MUTATIONS; i++) {
        char *e = malloc(len + 16);
        memcpy(e, buf, len);
        size_t el = len;
        int nmut = 1 + (int)(pc_rng_uniform(&rng) * 3);
        for (int j = 0; j < nmut; j++) {
            size_t at = (size_t)(pc_rng_uniform(&rng) * (double)el);
            int op = (int)(pc_rng_uniform(&rng) * 4);
            static const char alphabet[] = "0123456789.-+eE \n#xk\0nai";
            char ch = alphabet[(size_t)(pc_rng_uniform(&rng) * (sizeof alphabet - 1))];
            if (op == 0 && el > 0) e[at] = ch;
            else if (op == 1 && el > 1) { memmove(e + at, e + at + 1, el - at - 1); el--; }
            else if (op == 2 && el < len + 15) { memmove(e + at + 1, e + at, el - at); e[at] = ch; el++; }
            else if (op == 3) el = at;
        }
        char *f = e;
        size_t fl = el;
        if (i % 2 && el > 1 && e[el - 1] == '\n' && !memchr(e, '\0', el)) f = rechecksum(e, el, &fl);
        pc_model r;
        char err[512] = "";
        int rc = pc_model_parse(f, fl, "F", &r, err, sizeof err);
        if (rc == PC_OK) ok += pc_model_check(&r, NULL, 0) == PC_OK;
        else if (err[0] && !strchr(err, '\n') && r.w == NULL) refused++;
        else bad++;
        pc_model_free(&r);
        if (f != e) free(f);
        free(e);
    }
    pc_test_ok(bad == 0 && ok + refused == MUTATIONS,
               "model_mutations_valid_or_one_line ok=%zu refused=%zu bad=%zu", ok, refused, bad);
    free(buf);
}

/* pc_model_predict is pc_narx_simulate / pc_elman_forward on the model's shape. */
static void test_predict(void)
{
    enum { N = 30 };
    double u[N], y[N], a[N], b[N], w[64], work[64];
    pc_rng rng;
    pc_rng_seed(&rng, 31);
    for (int i = 0; i < N; i++) u[i] = pc_rng_uniform(&rng), y[i] = pc_rng_uniform(&rng);
    pc_model m;
    make(&m, PC_MODEL_NARX, w);
    for (size_t p = 0; p < m.n_param; p++) w[p] = pc_rng_uniform_range(&rng, -0.8, 0.8);
    pc_nn net;
    pc_nn_shape(&net, pc_tdl_ncols(&m.tdl), m.n_hid, m.lambda);
    pc_narx_predictor p;
    pc_narx_predictor_nn(&p, &net);
    int ok = 1;
    const size_t hs[3] = {1, 4, PC_NARX_FREERUN};
    for (int i = 0; i < 3; i++) {
        ok &= pc_model_predict(&m, u, y, N, 3, N - 3, hs[i], a) == PC_OK;
        pc_narx_simulate(&p, w, &m.tdl, u, y, N, 3, N - 3, hs[i], work, b);
        ok &= memcmp(a, b, (N - 3) * sizeof *a) == 0;
    }
    pc_test_ok(ok, "model_predict_narx_is_simulate_bitwise");
    pc_test_ok(pc_model_predict(&m, u, y, N, 2, 5, 1, a) == PC_ESHORT, "model_predict_err_before_delays");
    pc_test_ok(pc_model_predict(&m, u, y, N, 3, N, 1, a) == PC_ESHORT, "model_predict_err_past_end");
    make(&m, PC_MODEL_ELMAN, w);
    for (size_t q = 0; q < m.n_param; q++) w[q] = pc_rng_uniform_range(&rng, -0.8, 0.8);
    pc_elman el;
    pc_elman_shape(&el, m.n_hid, m.lambda);
    pc_elman_workspace *ws = pc_elman_workspace_alloc(m.n_hid, N);
    pc_model_predict(&m, u, NULL, N, 5, N - 5, 0, a);
    pc_elman_forward(&el, w, u + 5, N - 5, NULL, ws, b, NULL);
    pc_test_ok(memcmp(a, b, (N - 5) * sizeof *a) == 0, "model_predict_elman_is_forward_from_t0_bitwise");
    pc_elman_workspace_free(ws);
    double us[N], ys[N];
    m.zero_input = 1;
    pc_model_scale(&m, u, y, N, us, ys);
    pc_test_ok(us[7] == 0.0 && ys[7] == (y[7] - m.sy.min) / (m.sy.max - m.sy.min),
               "model_scale_zero_input_and_eq13");
}

/* Kind poly: its terms section round-trips, its predictions are the
 * polynomial predictor's, and a bad term is refused; and a dead time (a
 * first input delay above 1) round-trips for the other kinds. */
static void test_poly_model(void)
{
    pc_poly_term terms[3] = {{{3, 0, 0}}, {{4, 4, 0}}, {{2, 1, 0}}};
    double w[3] = {-0.605, -0.163, 0.1 + 0.2};
    pc_model m;
    memset(&m, 0, sizeof m);
    m.kind = PC_MODEL_POLY;
    pc_tdl_init(&m.tdl, 1, 2, 2);
    m.first_target = 2;
    strcpy(m.input_column, "u");
    strcpy(m.output_column, "y");
    m.su = (pc_minmax){0, 1}, m.sy = (pc_minmax){0, 1};
    m.n_param = m.n_terms = 3;
    m.terms = terms;
    m.w = w;
    char err[512] = "";
    pc_test_ok(pc_model_check(&m, err, sizeof err) == PC_OK, "model_poly_check %s", err);
    size_t len, el;
    char *buf = write_str(&m, &len);
    pc_model r;
    int rc = buf ? pc_model_parse(buf, len, "mem", &r, err, sizeof err) : -99;
    pc_test_ok(rc == PC_OK && r.kind == PC_MODEL_POLY && r.n_terms == 3 &&
                   !memcmp(r.terms, terms, sizeof terms) && !memcmp(r.w, w, sizeof w) &&
                   r.tdl.in_first == 1 && strstr(buf, "\nterms 3\n3 0 0\n4 4 0\n2 1 0\nparameters 3\n"),
               "model_poly_roundtrip_bitwise rc=%d %s", rc, err);
    enum { N = 20 };
    double u[N], y[N], a[N], b[N], work[16];
    pc_rng rng;
    pc_rng_seed(&rng, 7);
    for (int i = 0; i < N; i++) u[i] = pc_rng_uniform(&rng), y[i] = pc_rng_uniform(&rng);
    pc_poly poly = {4, 3, terms};
    pc_narx_predictor p;
    pc_narx_predictor_poly(&p, &poly);
    int ok = rc == PC_OK;
    const size_t hs[3] = {1, 3, PC_NARX_FREERUN};
    for (int i = 0; ok && i < 3; i++) {
        ok &= pc_model_predict(&r, u, y, N, 2, N - 2, hs[i], a) == PC_OK;
        pc_narx_simulate(&p, w, &r.tdl, u, y, N, 2, N - 2, hs[i], work, b);
        ok &= memcmp(a, b, (N - 2) * sizeof *a) == 0;
    }
    pc_test_ok(ok, "model_poly_predict_is_simulate_bitwise");
    pc_model_free(&r);
    char *e = edit(buf, len, "\n4 4 0\n", "\n5 4 0\n", &el);
    /* the edited term's line number, counted in the file (the header's
     * provenance lines come before it) */
    char want[128] = "";
    if (e) {
        size_t line = 2; /* the term follows the newline the match starts with */
        for (const char *c = e; c < strstr(e, "\n5 4 0\n"); c++) line += *c == '\n';
        snprintf(want, sizeof want, "line %zu: term 2 '5 4 0' is not 'A B C': columns 1..4", line);
    }
    refuse("poly_term_out_of_range", e, el, PC_EPARSE, want);
    free(e);
    e = edit(buf, len, "\n2 1 0\n", "\n1 2 0\n", &el);
    refuse("poly_term_increasing", e, el, PC_EPARSE, "term 3 '1 2 0' is not 'A B C'");
    free(e);
    e = edit(buf, len, "\n2 1 0\n", "\n2 1\n", &el);
    refuse("poly_term_two_fields", e, el, PC_EPARSE, "term 3 '2 1' is not 'A B C'");
    free(e);
    e = edit(buf, len, "terms 3\n", "terms 0\n", &el);
    refuse("poly_no_terms", e, el, PC_EPARSE, "term count '0' is not a count from 1");
    free(e);
    e = edit(buf, len, "terms 3\n", "terms 4\n", &el);
    refuse("poly_term_count_short", e, el, PC_EPARSE, "term 4 'parameters 3' is not 'A B C'");
    free(e);
    e = edit(buf, len, "hidden 0\n", "hidden 2\n", &el);
    refuse("poly_hidden", e, el, PC_EPARSE, "2 hidden nodes do not fit a model of kind poly");
    free(e);
    free(buf);
    /* a dead time: taps u(t-3)..u(t-5) */
    double wn[64];
    make(&m, PC_MODEL_ARX, wn);
    pc_tdl_init(&m.tdl, 3, 5, 2);
    m.first_target = 5;
    m.n_param = pc_model_nparam(PC_MODEL_ARX, &m.tdl, 0);
    buf = write_str(&m, &len);
    rc = buf ? pc_model_parse(buf, len, "mem", &r, err, sizeof err) : -99;
    pc_test_ok(rc == PC_OK && r.tdl.in_first == 3 && r.tdl.in_last == 5 && r.n_param == 6 &&
                   strstr(buf, "\ninput_delays 3 5\n"), "model_dead_time_roundtrip rc=%d %s", rc, err);
    pc_model_free(&r);
    free(buf);
}

int main(void)
{
    test_roundtrip();
    test_poly_model();
    test_predict();
    test_refusals();
    test_mutations();
    test_records();
    return pc_test_summary();
}
