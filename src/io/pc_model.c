/* pc_model.c -- the saved-model text format of pc_model.h: writer, strict
 * reader (built to take any bytes: every length is checked before use, every
 * allocation is bounded by the input's size) and the POSIX cksum checksum. */
#define _POSIX_C_SOURCE 200809L
#include "pc_model.h"
#include "pc_elman.h"
#include "pc_err.h"
#include "pc_io.h"
#include "pc_locale.h"
#include "pc_narx.h"
#include "pc_nn.h"
#include "pc_size.h"
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* Largest delay and hidden-layer size a model file may declare: far beyond any
 * use, small enough that the parameter count cannot overflow. */
#define MAX_DELAY 1000000u
#define MAX_HIDDEN 1000000u
#define MAX_TERMS 1000000u

static const char *const KINDS[] = {NULL, "narx", "arx", "bp", "elman", "poly"};

const char *pc_model_kind_name(int kind)
{
    return kind >= PC_MODEL_NARX && kind <= PC_MODEL_POLY ? KINDS[kind] : NULL;
}

/* A poly model's terms fit its delay line: 1 if so. */
static int terms_ok(const pc_model *m)
{
    if (m->n_terms == 0 || !m->terms || m->n_terms > MAX_TERMS) return 0;
    const size_t nc = pc_tdl_ncols(&m->tdl);
    for (size_t j = 0; j < m->n_terms; j++)
        if (!pc_poly_term_valid(&m->terms[j], nc)) return 0;
    return 1;
}

/* The number of parameters of m's kind and shape (poly: its terms), or 0. */
static size_t model_nparam(const pc_model *m)
{
    if (m->kind != PC_MODEL_POLY) return pc_model_nparam(m->kind, &m->tdl, m->n_hid);
    if (m->n_hid != 0 || m->tdl.in_first > m->tdl.in_last || m->tdl.in_last > MAX_DELAY ||
        m->tdl.fb_last > MAX_DELAY || !terms_ok(m))
        return 0;
    return m->n_terms;
}

size_t pc_model_nparam(int kind, const pc_tdl *tdl, size_t n_hid)
{
    if (!tdl || tdl->in_first > tdl->in_last ||
        tdl->in_last > MAX_DELAY || tdl->fb_last > MAX_DELAY || n_hid > MAX_HIDDEN)
        return 0;
    const size_t nc = pc_tdl_ncols(tdl);
    switch (kind) {
    case PC_MODEL_NARX:
    case PC_MODEL_BP:
        if (n_hid == 0 || (kind == PC_MODEL_BP && tdl->fb_last != 0)) return 0;
        return pc_size_muladd(n_hid, nc + 2, 1); /* nh*ni + 2nh + 1 */
    case PC_MODEL_ARX:
        return n_hid == 0 ? nc + 1 : 0;
    case PC_MODEL_ELMAN:
        if (n_hid == 0 || tdl->in_first != 0 || tdl->in_last != 0 || tdl->fb_last != 0) return 0;
        return pc_size_muladd(n_hid, n_hid + 3, 1); /* nh^2 + 3nh + 1 */
    default:
        return 0;
    }
}

/* A column name fits the format: 1..PC_MODEL_NAME_MAX bytes, no control
 * characters (bytes >= 0x80 allowed for UTF-8). */
static int name_ok(const char *s, size_t len)
{
    if (len == 0 || len > PC_MODEL_NAME_MAX) return 0;
    for (size_t i = 0; i < len; i++) {
        unsigned char c = (unsigned char)s[i];
        if (c < 0x20 || c == 0x7f) return 0;
    }
    return 1;
}

int pc_model_check(const pc_model *m, char *err, size_t errlen)
{
    if (!m) return PC_EINVAL;
    const char *k = pc_model_kind_name(m->kind);
    if (!k) {
        pc_err_set(err, errlen, "unknown model kind %d", m->kind);
        return PC_EINVAL;
    }
    size_t P = model_nparam(m);
    if (P == 0 && m->kind == PC_MODEL_POLY) {
        pc_err_set(err, errlen, "the terms of a poly model do not fit taps %zu..%zu and feedback %zu "
                   "(or hidden is not 0)", m->tdl.in_first, m->tdl.in_last, m->tdl.fb_last);
        return PC_EINVAL;
    }
    if (P == 0) {
        pc_err_set(err, errlen, "taps %zu..%zu, feedback %zu and %zu hidden nodes do not fit a model of kind %s",
               m->tdl.in_first, m->tdl.in_last, m->tdl.fb_last, m->n_hid, k);
        return PC_EINVAL;
    }
    if (m->n_param != P) {
        pc_err_set(err, errlen, "a %s model of this shape has %zu parameters, not %zu", k, P, m->n_param);
        return PC_EINVAL;
    }
    const int linear = m->kind == PC_MODEL_ARX || m->kind == PC_MODEL_POLY;
    if (linear ? m->lambda != 0.0 : !(isfinite(m->lambda) && m->lambda > 0.0)) {
        pc_err_set(err, errlen, "lambda %.17g is not valid for a %s model", m->lambda, k);
        return PC_EINVAL;
    }
    if (m->first_target < pc_tdl_maxdelay(&m->tdl)) {
        pc_err_set(err, errlen, "first target %zu precedes the largest delay %zu", m->first_target + 1,
               pc_tdl_maxdelay(&m->tdl));
        return PC_EINVAL;
    }
    if (m->zero_input != 0 && m->zero_input != 1) {
        pc_err_set(err, errlen, "zero_input must be 0 or 1");
        return PC_EINVAL;
    }
    if (!name_ok(m->input_column, strlen(m->input_column)) ||
        !name_ok(m->output_column, strlen(m->output_column))) {
        pc_err_set(err, errlen, "a column name is empty, longer than %d bytes or has control characters",
               PC_MODEL_NAME_MAX);
        return PC_EINVAL;
    }
    const pc_minmax *s[2] = {&m->su, &m->sy};
    for (int i = 0; i < 2; i++)
        if (!isfinite(s[i]->min) || !isfinite(s[i]->max) || !(s[i]->min < s[i]->max)) {
            pc_err_set(err, errlen, "the %s scaling [%.17g, %.17g] is not a finite range with min < max",
                   i ? "output" : "input", s[i]->min, s[i]->max);
            return PC_EINVAL;
        }
    if (!m->w) {
        pc_err_set(err, errlen, "no parameters");
        return PC_EINVAL;
    }
    for (size_t p = 0; p < P; p++)
        if (!isfinite(m->w[p])) {
            pc_err_set(err, errlen, "parameter %zu is not finite", p + 1);
            return PC_EINVAL;
        }
    return PC_OK;
}

/* ---- POSIX cksum: CRC-32, polynomial 0x04C11DB7, MSB first, the length
 * appended least significant byte first, result complemented ---- */

static unsigned long crc_step(unsigned long crc, unsigned char c)
{
    crc ^= (unsigned long)c << 24;
    for (int b = 0; b < 8; b++)
        crc = (crc & 0x80000000ul) ? ((crc << 1) ^ 0x04C11DB7ul) : (crc << 1);
    return crc & 0xFFFFFFFFul;
}

unsigned long pc_model_cksum(const void *buf, size_t n)
{
    const unsigned char *p = buf;
    unsigned long crc = 0;
    for (size_t i = 0; i < n; i++) crc = crc_step(crc, p[i]);
    for (size_t len = n; len; len >>= 8) crc = crc_step(crc, (unsigned char)(len & 0xFF));
    return ~crc & 0xFFFFFFFFul;
}

/* ---- writer ---- */

int pc_model_write(FILE *fp, const pc_model *m, const char *program,
                   const char *const *notes, size_t n_notes)
{
    if (!fp || !m || !program || (n_notes && !notes)) return PC_EINVAL;
    if (pc_model_check(m, NULL, 0) != PC_OK) return PC_EINVAL;
    for (size_t i = 0; i < n_notes; i++)
        if (!notes[i] || strchr(notes[i], '\n')) return PC_EINVAL;
    char *buf = NULL;
    size_t len = 0;
    FILE *ms = open_memstream(&buf, &len);
    if (!ms) return PC_ENOMEM;
    /* %.17g in the C locale: a reader anywhere gets the same doubles back */
    pc_locale_saved loc = pc_locale_c_begin();
    fprintf(ms, "# pcfit model file, format %d (see src/pc_model.h)\n", PC_MODEL_VERSION);
    pc_io_provenance(ms, program);
    for (size_t i = 0; i < n_notes; i++) fprintf(ms, "# %s\n", notes[i]);
    fprintf(ms, "pcmodel %d\n", PC_MODEL_VERSION);
    fprintf(ms, "kind %s\n", pc_model_kind_name(m->kind));
    fprintf(ms, "input_delays %zu %zu\n", m->tdl.in_first, m->tdl.in_last);
    fprintf(ms, "feedback_delays %zu\n", m->tdl.fb_last);
    fprintf(ms, "hidden %zu\n", m->n_hid);
    fprintf(ms, "lambda %.17g\n", m->lambda);
    fprintf(ms, "first_target %zu\n", m->first_target + 1);
    fprintf(ms, "zero_input %d\n", m->zero_input);
    fprintf(ms, "input_column %s\n", m->input_column);
    fprintf(ms, "output_column %s\n", m->output_column);
    fprintf(ms, "input_scale %.17g %.17g\n", m->su.min, m->su.max);
    fprintf(ms, "output_scale %.17g %.17g\n", m->sy.min, m->sy.max);
    if (m->kind == PC_MODEL_POLY) {
        fprintf(ms, "terms %zu\n", m->n_terms);
        for (size_t j = 0; j < m->n_terms; j++)
            fprintf(ms, "%u %u %u\n", m->terms[j].f[0], m->terms[j].f[1], m->terms[j].f[2]);
    }
    fprintf(ms, "parameters %zu\n", m->n_param);
    for (size_t p = 0; p < m->n_param; p++) fprintf(ms, "%.17g\n", m->w[p]);
    pc_locale_c_end(loc);
    int bad = ferror(ms);
    if (fclose(ms) != 0 || bad || !buf) {
        free(buf);
        return PC_ENOMEM;
    }
    int rc = PC_OK;
    if (fwrite(buf, 1, len, fp) != len ||
        fprintf(fp, "checksum %lu %zu\n", pc_model_cksum(buf, len), len) < 0)
        rc = PC_EIO;
    free(buf);
    return rc;
}

/* ---- reader ---- */

/* The lines of a buffer, walked one at a time. */
typedef struct {
    const char *buf;
    size_t len, pos;   /* next line starts at pos */
    size_t end;        /* where the checksum line starts: the body stops there */
    size_t lineno;     /* number of the line last returned */
    const char *s;     /* the line last returned, without its newline */
    size_t n;          /* its length */
} lines;

/* Next line before `end`; 0 at the end.  Every line ends in '\n' (checked
 * before the walk). */
static int next(lines *L)
{
    if (L->pos >= L->end) return 0;
    const char *s = L->buf + L->pos;
    const char *nl = memchr(s, '\n', L->end - L->pos);
    if (!nl) return 0;
    L->s = s;
    L->n = (size_t)(nl - s);
    L->pos += L->n + 1;
    L->lineno++;
    return 1;
}

/* The current line, printable (pc_io_show), for a message. */
static void show(const lines *L, char *out, size_t cap) { pc_io_show(out, cap, L->s, L->n); }

/* Split the current line "KEY V1 ... Vk" into k tokens (each < 64 bytes, no
 * empty ones) copied to tok[i]; 0 if the line is not exactly that. */
static int fields(const lines *L, const char *key, size_t k, char tok[][64])
{
    size_t kl = strlen(key);
    if (L->n < kl + 1 || memcmp(L->s, key, kl) != 0 || L->s[kl] != ' ') return 0;
    const char *p = L->s + kl + 1, *e = L->s + L->n;
    for (size_t i = 0; i < k; i++) {
        const char *q = p;
        while (q < e && *q != ' ') q++;
        size_t n = (size_t)(q - p);
        if (n == 0 || n >= 64) return 0;
        memcpy(tok[i], p, n);
        tok[i][n] = '\0';
        if (i + 1 < k) {
            if (q == e) return 0;
            p = q + 1;
        } else if (q != e) {
            return 0;
        }
    }
    return 1;
}

/* The k tokens, printable (pc_io_show: a CR, an escape sequence or any other
 * control byte as \xHH), for a message. */
static void show_tokens(char tok[][64], size_t k, char st[][200])
{
    for (size_t i = 0; i < k; i++) pc_io_show(st[i], sizeof st[i], tok[i], strlen(tok[i]));
}

static int get_u64(const char *s, size_t *v, size_t max)
{
    uint64_t x;
    if (pc_parse_u64(s, &x) != PC_OK || x > max) return 0;
    *v = (size_t)x;
    return 1;
}

/* The checksum's message: alone for an edit that keeps every line valid,
 * appended to a line's message otherwise. */
#define SUM_MISMATCH                                                                     \
    "checksum mismatch: the file was edited, truncated or damaged "                     \
    "(`head -n -1 FILE | cksum` must print the last line's numbers)"

int pc_model_parse(const char *buf, size_t len, const char *name, pc_model *m, char *err,
                   size_t errlen)
{
    memset(m, 0, sizeof *m);
    if (!buf || !name) return PC_EINVAL;
    if (len == 0) {
        pc_err_set(err, errlen, "%s: empty file, not a pcfit model", name);
        return PC_EPARSE;
    }
    if (memchr(buf, '\0', len)) {
        pc_err_set(err, errlen, "%s: contains a NUL byte, not a pcfit model file", name);
        return PC_EPARSE;
    }
    const char *cr = memchr(buf, '\r', len);
    if (cr && (size_t)(cr - buf) + 1 < len && cr[1] == '\n') {
        size_t line = 1;
        for (const char *q = buf; q < cr; q++) line += *q == '\n';
        pc_err_set(err, errlen, "%s: line %zu: ends in CR LF; a pcfit model file ends its lines in "
                   "LF only (converted by an editor?)", name, line);
        return PC_EPARSE;
    }
    lines L = {buf, len, 0, len, 0, NULL, 0};
    char shown[200], tok[2][64], st[2][200];
    /* The magic line, after the comment lines. */
    int found = 0;
    while (L.pos < len) {
        const char *nl = memchr(buf + L.pos, '\n', len - L.pos);
        size_t n = nl ? (size_t)(nl - (buf + L.pos)) : len - L.pos;
        L.s = buf + L.pos, L.n = n, L.lineno++;
        L.pos += n + (nl ? 1 : 0);
        if (n > 0 && L.s[0] == '#') continue;
        found = 1;
        break;
    }
    if (!found) {
        pc_err_set(err, errlen, "%s: only comment lines, not a pcfit model file", name);
        return PC_EPARSE;
    }
    if (!fields(&L, "pcmodel", 1, tok)) {
        show(&L, shown, sizeof shown);
        pc_err_set(err, errlen, "%s: line %zu: not a pcfit model file (expected 'pcmodel %d', found '%s')",
               name, L.lineno, PC_MODEL_VERSION, shown);
        return PC_EPARSE;
    }
    size_t version;
    show_tokens(tok, 1, st);
    if (!get_u64(tok[0], &version, SIZE_MAX)) {
        pc_err_set(err, errlen, "%s: line %zu: format version '%s' is not a number", name, L.lineno, st[0]);
        return PC_EPARSE;
    }
    if (version != PC_MODEL_VERSION) {
        pc_err_set(err, errlen, "%s: line %zu: model format version %zu; this program reads version %d",
               name, L.lineno, version, PC_MODEL_VERSION);
        return PC_EPARSE;
    }
    /* The checksum line closes the file and covers every byte before it. */
    if (buf[len - 1] != '\n') {
        pc_err_set(err, errlen, "%s: truncated: the last line has no newline (no checksum line)", name);
        return PC_EPARSE;
    }
    size_t last = len - 1;
    while (last > 0 && buf[last - 1] != '\n') last--;
    lines C = {buf, len, last, len, 0, NULL, 0};
    next(&C);
    if (last < L.pos || !fields(&C, "checksum", 2, tok)) {
        pc_err_set(err, errlen, "%s: truncated or edited: the last line is not 'checksum CRC LENGTH'", name);
        return PC_EPARSE;
    }
    size_t crc, clen;
    if (!get_u64(tok[0], &crc, 0xFFFFFFFFu) || !get_u64(tok[1], &clen, SIZE_MAX)) {
        pc_err_set(err, errlen, "%s: the checksum line is malformed", name);
        return PC_EPARSE;
    }
    /* The checksum is judged after the body, so that a hand edit that breaks
     * a line is named by its line as well. */
    const int sum_ok = clen == last && crc == pc_model_cksum(buf, last);
    /* The body, key by key. */
    L.end = last;
    int rc = PC_EPARSE;
#define LINE(key, k)                                                                     \
    do {                                                                                 \
        if (!next(&L)) {                                                                 \
            pc_err_set(err, errlen, "%s: line %zu: expected '%s', found the checksum line",  \
                   name, L.lineno + 1, key);                                             \
            goto fail;                                                                   \
        }                                                                                \
        if (!fields(&L, key, k, tok)) {                                                  \
            show(&L, shown, sizeof shown);                                               \
            pc_err_set(err, errlen, "%s: line %zu: expected '%s' with %d value%s, found '%s'", \
                   name, L.lineno, key, k, k == 1 ? "" : "s", shown);                   \
            goto fail;                                                                   \
        }                                                                                \
        show_tokens(tok, k, st);                                                         \
    } while (0)
#define BAD(...)                                                                         \
    do {                                                                                 \
        char msg_[512];                                                                  \
        pc_err_set(msg_, sizeof msg_, __VA_ARGS__);                                      \
        pc_err_set(err, errlen, "%s: line %zu: %s", name, L.lineno, msg_);                   \
        goto fail;                                                                       \
    } while (0)
    LINE("kind", 1);
    for (int k = PC_MODEL_NARX; k <= PC_MODEL_POLY; k++)
        if (strcmp(tok[0], KINDS[k]) == 0) m->kind = k;
    if (!m->kind) BAD("unknown model kind '%s' (narx, arx, bp, elman or poly)", st[0]);
    LINE("input_delays", 2);
    if (!get_u64(tok[0], &m->tdl.in_first, MAX_DELAY) || !get_u64(tok[1], &m->tdl.in_last, MAX_DELAY) ||
        m->tdl.in_first > m->tdl.in_last)
        BAD("input delays '%s %s' are not A B with A <= B <= %u", st[0], st[1], MAX_DELAY);
    LINE("feedback_delays", 1);
    if (!get_u64(tok[0], &m->tdl.fb_last, MAX_DELAY))
        BAD("feedback delays '%s' are not a count up to %u", st[0], MAX_DELAY);
    LINE("hidden", 1);
    if (!get_u64(tok[0], &m->n_hid, MAX_HIDDEN))
        BAD("hidden '%s' is not a count up to %u", st[0], MAX_HIDDEN);
    LINE("lambda", 1);
    if (pc_parse_double(tok[0], &m->lambda) != PC_OK) BAD("lambda '%s' is not a number", st[0]);
    LINE("first_target", 1);
    size_t ft;
    if (!get_u64(tok[0], &ft, SIZE_MAX) || ft == 0) BAD("first target '%s' is not a sample number >= 1", st[0]);
    m->first_target = ft - 1;
    LINE("zero_input", 1);
    size_t z;
    if (!get_u64(tok[0], &z, 1)) BAD("zero_input '%s' is not 0 or 1", st[0]);
    m->zero_input = (int)z;
    static const char *const NAMES[2] = {"input_column", "output_column"};
    for (int i = 0; i < 2; i++) {
        char *dst = i ? m->output_column : m->input_column;
        size_t kl = strlen(NAMES[i]);
        if (!next(&L)) {
            pc_err_set(err, errlen, "%s: line %zu: expected '%s', found the checksum line", name,
                   L.lineno + 1, NAMES[i]);
            goto fail;
        }
        if (L.n < kl + 1 || memcmp(L.s, NAMES[i], kl) != 0 || L.s[kl] != ' ' ||
            !name_ok(L.s + kl + 1, L.n - kl - 1)) {
            show(&L, shown, sizeof shown);
            pc_err_set(err, errlen, "%s: line %zu: expected '%s NAME' (1-%d printable bytes), found '%s'",
                   name, L.lineno, NAMES[i], PC_MODEL_NAME_MAX, shown);
            goto fail;
        }
        memcpy(dst, L.s + kl + 1, L.n - kl - 1);
        dst[L.n - kl - 1] = '\0';
    }
    static const char *const SCALES[2] = {"input_scale", "output_scale"};
    for (int i = 0; i < 2; i++) {
        pc_minmax *s = i ? &m->sy : &m->su;
        LINE(SCALES[i], 2);
        if (pc_parse_double(tok[0], &s->min) != PC_OK || pc_parse_double(tok[1], &s->max) != PC_OK ||
            !(s->min < s->max))
            BAD("%s '%s %s' is not MIN MAX with MIN < MAX", SCALES[i], st[0], st[1]);
    }
    if (m->kind == PC_MODEL_POLY) {
        char t3[3][64];
        LINE("terms", 1);
        if (!get_u64(tok[0], &m->n_terms, MAX_TERMS) || m->n_terms == 0)
            BAD("term count '%s' is not a count from 1 to %u", st[0], MAX_TERMS);
        /* each term line holds at least six bytes */
        if (m->n_terms > (L.end - L.pos) / 6) BAD("the file is too short for %zu terms", m->n_terms);
        m->terms = calloc(m->n_terms, sizeof *m->terms);
        if (!m->terms) {
            pc_err_set(err, errlen, "%s: out of memory", name);
            rc = PC_ENOMEM;
            goto fail;
        }
        const size_t nc = pc_tdl_ncols(&m->tdl);
        for (size_t j = 0; j < m->n_terms; j++) {
            if (!next(&L)) {
                pc_err_set(err, errlen, "%s: line %zu: %zu of %zu terms, then the checksum line", name,
                           L.lineno + 1, j, m->n_terms);
                goto fail;
            }
            /* "A B C": the fields parser takes a key, so split by hand */
            char line[200];
            size_t n = L.n < sizeof line - 1 ? L.n : sizeof line - 1;
            memcpy(line, L.s, n);
            line[n] = '\0';
            size_t f[3];
            int ok = sscanf(line, "%63[0-9] %63[0-9] %63[0-9]", t3[0], t3[1], t3[2]) == 3;
            if (ok) {
                char again[200];
                snprintf(again, sizeof again, "%s %s %s", t3[0], t3[1], t3[2]);
                ok = strlen(again) == L.n && memcmp(again, L.s, L.n) == 0;
            }
            for (int i = 0; ok && i < 3; i++) ok = get_u64(t3[i], &f[i], 65535);
            if (ok) {
                for (int i = 0; i < 3; i++) m->terms[j].f[i] = (unsigned)f[i];
                ok = pc_poly_term_valid(&m->terms[j], nc);
            }
            if (!ok) {
                show(&L, shown, sizeof shown);
                BAD("term %zu '%s' is not 'A B C': columns 1..%zu, non-increasing, 0 unused", j + 1,
                    shown, nc);
            }
        }
    }
    LINE("parameters", 1);
    size_t P = model_nparam(m);
    if (!get_u64(tok[0], &m->n_param, SIZE_MAX)) BAD("parameter count '%s' is not a number", st[0]);
    if (P == 0) BAD("taps %zu..%zu, feedback %zu and %zu hidden nodes do not fit a model of kind %s",
                    m->tdl.in_first, m->tdl.in_last, m->tdl.fb_last, m->n_hid, KINDS[m->kind]);
    if (m->n_param != P) BAD("a %s model of this shape has %zu parameters, not %zu", KINDS[m->kind], P,
                             m->n_param);
    /* Each parameter line holds at least two bytes: never allocate more than
     * the file could hold. */
    if (P > (L.end - L.pos) / 2) BAD("the file is too short for %zu parameters", P);
    m->w = malloc(P * sizeof *m->w);
    if (!m->w) {
        pc_err_set(err, errlen, "%s: out of memory", name);
        rc = PC_ENOMEM;
        goto fail;
    }
    for (size_t p = 0; p < P; p++) {
        if (!next(&L)) {
            pc_err_set(err, errlen, "%s: line %zu: %zu of %zu parameters, then the checksum line", name,
                   L.lineno + 1, p, P);
            goto fail;
        }
        char num[64];
        if (L.n == 0 || L.n >= sizeof num) BAD("parameter %zu is not a number", p + 1);
        memcpy(num, L.s, L.n);
        num[L.n] = '\0';
        if (pc_parse_double(num, &m->w[p]) != PC_OK) {
            show(&L, shown, sizeof shown);
            BAD("parameter %zu '%s' is not a number", p + 1, shown);
        }
    }
    if (next(&L)) BAD("a line after the %zu parameters, before the checksum line", P);
#undef LINE
#undef BAD
    char why[200];
    if (pc_model_check(m, why, sizeof why) != PC_OK) {
        pc_err_set(err, errlen, "%s: %s", name, why);
        rc = PC_EINVAL;
        goto fail;
    }
    if (!sum_ok) {
        pc_err_set(err, errlen, "%s: %s", name, SUM_MISMATCH);
        goto fail;
    }
    return PC_OK;
fail:
    if (!sum_ok && err && errlen) {
        char first[512];
        snprintf(first, sizeof first, "%s", err);
        if (!strstr(first, SUM_MISMATCH)) pc_err_set(err, errlen, "%s; and %s", first, SUM_MISMATCH);
    }
    pc_model_free(m);
    return rc;
}

int pc_model_read(const char *path, pc_model *m, char *err, size_t errlen)
{
    memset(m, 0, sizeof *m);
    if (!path) return PC_EINVAL;
    int use_stdin = strcmp(path, "-") == 0;
    FILE *fp = use_stdin ? stdin : fopen(path, "rb");
    if (!fp) {
        pc_err_set(err, errlen, "%s: cannot open: %s", path, strerror(errno));
        return PC_EIO;
    }
    char *buf = NULL;
    size_t len = 0, cap = 0;
    int rc = PC_OK;
    for (;;) {
        if (len == cap) {
            size_t nc = cap ? 2 * cap : 65536;
            if (cap >= PC_MODEL_MAX_BYTES) {
                pc_err_set(err, errlen, "%s: larger than %zu bytes, not a pcfit model", path,
                       PC_MODEL_MAX_BYTES);
                rc = PC_EIO;
                break;
            }
            char *nb = realloc(buf, nc);
            if (!nb) {
                pc_err_set(err, errlen, "%s: out of memory", path);
                rc = PC_ENOMEM;
                break;
            }
            buf = nb, cap = nc;
        }
        size_t got = fread(buf + len, 1, cap - len, fp);
        len += got;
        if (got == 0) {
            if (ferror(fp)) {
                pc_err_set(err, errlen, "%s: read error", path);
                rc = PC_EIO;
            }
            break;
        }
    }
    if (!use_stdin) fclose(fp);
    if (rc == PC_OK) rc = pc_model_parse(buf ? buf : "", len, path, m, err, errlen);
    free(buf);
    return rc;
}

void pc_model_scale(const pc_model *m, const double *u, const double *y, size_t n,
                    double *u_out, double *y_out)
{
    pc_minmax_apply(&m->su, u, n, u_out);
    pc_minmax_apply(&m->sy, y, n, y_out);
    if (m->zero_input)
        for (size_t i = 0; i < n; i++) u_out[i] = 0.0;
}

int pc_model_predict(const pc_model *m, const double *u, const double *y, size_t n_series,
                     size_t t0, size_t n, size_t horizon, double *out)
{
    if (!m || !m->w || !u || !out || n == 0) return PC_EINVAL;
    if (model_nparam(m) != m->n_param || m->n_param == 0) return PC_EINVAL;
    if (t0 > n_series || n > n_series - t0) return PC_ESHORT;
    if (m->kind == PC_MODEL_ELMAN) {
        pc_elman net;
        if (pc_elman_shape(&net, m->n_hid, m->lambda)) return PC_EINVAL;
        pc_elman_workspace *ws = pc_elman_workspace_alloc(m->n_hid, n);
        if (!ws) return PC_ENOMEM;
        int rc = pc_elman_forward(&net, m->w, u + t0, n, NULL, ws, out, NULL);
        pc_elman_workspace_free(ws);
        return rc;
    }
    pc_nn net;
    pc_narx_predictor p;
    pc_poly poly = {pc_tdl_ncols(&m->tdl), m->n_terms, m->terms};
    if (m->kind == PC_MODEL_ARX) {
        if (pc_narx_predictor_arx(&p, &m->tdl)) return PC_EINVAL;
    } else if (m->kind == PC_MODEL_POLY) {
        if (pc_narx_predictor_poly(&p, &poly)) return PC_EINVAL;
    } else {
        if (pc_nn_shape(&net, pc_tdl_ncols(&m->tdl), m->n_hid, m->lambda)) return PC_EINVAL;
        if (pc_narx_predictor_nn(&p, &net)) return PC_EINVAL;
        if (m->kind == PC_MODEL_BP) horizon = 1; /* no feedback: every horizon is the same */
    }
    double *work = malloc(pc_narx_sim_worklen(&p, horizon, n) * sizeof *work);
    if (!work) return PC_ENOMEM;
    int rc = pc_narx_simulate(&p, m->w, &m->tdl, u, y, n_series, t0, n, horizon, work, out);
    free(work);
    return rc;
}

void pc_model_free(pc_model *m)
{
    if (!m) return;
    free(m->w);
    free(m->terms);
    memset(m, 0, sizeof *m);
}
