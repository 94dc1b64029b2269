/* pc_cli.c -- fatal errors, strict arguments and all-or-nothing outputs for
 * the tools and experiment programs (see pc_cli.h). */
#define _XOPEN_SOURCE 700 /* realpath */
#include "pc_cli.h"
#include "pc_blas.h"
#include "pc_err.h"
#include "pc_io.h"
#include <signal.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static const char *prog = "pc";

/* Pending outputs.  The signal handler reads only `tmp_paths` and
 * `n_pending`, and calls only unlink and raise (async-signal-safe): a path is
 * stored before the count that publishes it is raised. */
static pc_out *outputs;
static const char **volatile tmp_paths;
static volatile sig_atomic_t n_pending;
static int cap_pending; /* capacity of both arrays, grown with signals blocked */

static const int SIGS[] = {SIGINT, SIGTERM, SIGHUP};

/* Block (or restore) the signals the handler serves, around every change of
 * the pending list, so that the handler never sees an entry whose file has
 * been opened but not yet published, or whose path has been freed. */
static void block_signals(sigset_t *old)
{
    sigset_t set;
    sigemptyset(&set);
    for (size_t i = 0; i < sizeof SIGS / sizeof SIGS[0]; i++) sigaddset(&set, SIGS[i]);
    sigprocmask(SIG_BLOCK, &set, old);
}

static void restore_signals(const sigset_t *old) { sigprocmask(SIG_SETMASK, old, NULL); }

static void remove_pending(void)
{
    sigset_t old;
    block_signals(&old);
    for (int i = 0; i < n_pending; i++) {
        tmp_paths[i] = NULL;
        pc_out_abort(&outputs[i]);
    }
    n_pending = 0;
    restore_signals(&old);
}

static void on_signal(int sig)
{
    for (int i = 0; i < n_pending; i++)
        if (tmp_paths[i]) unlink(tmp_paths[i]);
    n_pending = 0;
    signal(sig, SIG_DFL);
    raise(sig);
}

void pc_cli_init(const char *name)
{
    prog = name;
    pc_blas_pin_threads();
    for (size_t i = 0; i < sizeof SIGS / sizeof SIGS[0]; i++) {
        /* A signal ignored at start stays ignored (nohup, `cmd &` from a
         * non-interactive shell), as coreutils' sort and split do: the
         * caller asked for the program to survive it. */
        struct sigaction sa, was;
        if (sigaction(SIGS[i], NULL, &was) == 0 && was.sa_handler == SIG_IGN) continue;
        memset(&sa, 0, sizeof sa);
        sa.sa_handler = on_signal;
        sigemptyset(&sa.sa_mask);
        sigaction(SIGS[i], &sa, NULL);
    }
}

const char *pc_cli_prog(void) { return prog; }

void pc_cli_die(const char *fmt, ...)
{
    va_list ap;
    fprintf(stderr, "%s: ", prog);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
    remove_pending();
    exit(2);
}

uint64_t pc_cli_u64(const char *what, const char *s)
{
    uint64_t v;
    if (!s) pc_cli_die("%s needs a value", what);
    if (pc_parse_u64(s, &v) != PC_OK) pc_cli_die("%s: '%s' is not a non-negative integer", what, s);
    return v;
}

double pc_cli_double(const char *what, const char *s)
{
    double v;
    if (!s) pc_cli_die("%s needs a value", what);
    if (pc_parse_double(s, &v) != PC_OK) pc_cli_die("%s: '%s' is not a number", what, s);
    return v;
}

/* The file a path names, for comparing outputs: the real path of its folder
 * and its last component ("a/../b/f", "./b/f" and "b/f" are one file), or the
 * path as given when the folder does not resolve.  malloc'ed; NULL if out of
 * memory. */
static char *identity(const char *path)
{
    if (strcmp(path, "-") == 0) return strdup("-");
    const char *slash = strrchr(path, '/');
    const char *base = slash ? slash + 1 : path;
    char *dir = slash ? strndup(path, (size_t)(slash - path) + (slash == path)) : strdup(".");
    if (!dir) return NULL;
    char *real = realpath(dir, NULL);
    free(dir);
    if (!real) return strdup(path);
    size_t n = strlen(real) + strlen(base) + 2;
    char *id = malloc(n);
    if (id) snprintf(id, n, "%s/%s", real, base);
    free(real);
    return id;
}

void pc_cli_outputs_distinct(const char *const *paths, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        if (!paths[i]) continue;
        char *a = identity(paths[i]);
        if (!a) pc_cli_die("out of memory");
        for (size_t j = 0; j < i; j++) {
            if (!paths[j]) continue;
            char *b = identity(paths[j]);
            if (!b) free(a), pc_cli_die("out of memory");
            int same = strcmp(a, b) == 0;
            free(b);
            if (same) {
                free(a);
                if (strcmp(paths[i], paths[j]) == 0)
                    pc_cli_die("%s: named twice as an output; give each output its own file", paths[i]);
                pc_cli_die("%s and %s: the same file named twice as an output; give each output its "
                           "own file", paths[j], paths[i]);
            }
        }
        free(a);
    }
}

FILE *pc_cli_create(const char *path)
{
    /* One output per file: two streams into one path would leave only the
     * last one renamed into place, or interleave on standard output. */
    if (!path) path = "-";
    for (int i = 0; i < n_pending; i++) {
        const char *paths[2] = {outputs[i].path ? outputs[i].path : "-", path};
        pc_cli_outputs_distinct(paths, 2);
    }
    int k = n_pending;
    sigset_t old;
    block_signals(&old); /* the temporary file exists from mkstemp on */
    if (k == cap_pending) {
        int nc = cap_pending ? 2 * cap_pending : 16;
        pc_out *no = realloc(outputs, (size_t)nc * sizeof *no);
        if (no) outputs = no;
        const char **np = no ? realloc((void *)tmp_paths, (size_t)nc * sizeof *np) : NULL;
        if (np) tmp_paths = np, cap_pending = nc;
        restore_signals(&old);
        if (!no || !np) pc_cli_die("out of memory");
        block_signals(&old);
    }
    int rc = pc_out_open(&outputs[k], path);
    if (rc == PC_OK) {
        tmp_paths[k] = outputs[k].tmp; /* NULL for standard output */
        n_pending = k + 1;
    }
    restore_signals(&old);
    if (rc == PC_ENOMEM) pc_cli_die("out of memory");
    if (rc != PC_OK) pc_cli_die("%s: cannot open for writing", path);
    return outputs[k].fp;
}

void pc_cli_finish(void)
{
    for (int i = 0; i < n_pending; i++) {
        pc_out *o = &outputs[i];
        if (o->fp && (fflush(o->fp) != 0 || ferror(o->fp)))
            pc_cli_die("%s: write failed", o->path ? o->path : "standard output");
    }
    /* Rename in creation order; a failure leaves the not yet renamed ones to
     * pc_cli_die.  Entry i is retired (shifted out) before the next. */
    while (n_pending > 0) {
        char path[1024];
        snprintf(path, sizeof path, "%s", outputs[0].path ? outputs[0].path : "standard output");
        sigset_t old;
        block_signals(&old); /* commit frees the path the handler would read */
        int rc = pc_out_commit(&outputs[0]);
        for (int i = 1; i < n_pending; i++) {
            outputs[i - 1] = outputs[i];
            tmp_paths[i - 1] = tmp_paths[i];
        }
        n_pending--;
        tmp_paths[n_pending] = NULL;
        restore_signals(&old);
        if (rc != PC_OK) pc_cli_die("%s: write failed", path);
    }
}

double pc_cli_kv(const char *path, const char *key)
{
    char err[512];
    double v;
    if (pc_io_kv_get(path, key, &v, err, sizeof err) != PC_OK) pc_cli_die("%s", err);
    return v;
}

size_t pc_cli_seed_list(const char *what, const char *list, uint64_t *seeds, size_t max)
{
    size_t n = 0;
    const char *s = list;
    for (;;) {
        size_t len = strcspn(s, ",");
        char tok[32];
        if (len == 0 || len >= sizeof tok) pc_cli_die("%s: '%s' is not a comma-separated list of seeds", what, list);
        memcpy(tok, s, len);
        tok[len] = '\0';
        if (n == max) pc_cli_die("%s: more than %zu seeds", what, max);
        seeds[n++] = pc_cli_u64(what, tok);
        if (s[len] == '\0') break;
        s += len + 1;
    }
    return n;
}

void pc_cli_template(const char *tmpl, uint64_t seed, char *buf, size_t n)
{
    const char *at = strchr(tmpl, '@');
    if (!at) pc_cli_die("template '%s' has no '@' for the seed", tmpl);
    int len = snprintf(buf, n, "%.*s%llu%s", (int)(at - tmpl), tmpl, (unsigned long long)seed, at + 1);
    if (len < 0 || (size_t)len >= n) pc_cli_die("template '%s': path too long", tmpl);
}

void pc_cli_pathf(char *buf, size_t n, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int len = vsnprintf(buf, n, fmt, ap);
    va_end(ap);
    if (len < 0 || (size_t)len >= n) pc_cli_die("output path too long (more than %zu bytes): %.60s...", n - 1, buf);
}

size_t pc_cli_split_tabs(char *line, char **f, size_t n)
{
    size_t k = 0;
    line[strcspn(line, "\r\n")] = '\0';
    for (char *p = line; k < n;) {
        f[k++] = p;
        char *t = strchr(p, '\t');
        if (!t) break;
        *t = '\0';
        p = t + 1;
    }
    return k;
}
