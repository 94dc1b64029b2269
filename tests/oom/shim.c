/* shim.c -- the failure-injection allocator of shim.h.  Live blocks are kept
 * in an open-addressing hash set (allocated with the real malloc), so that a
 * pointer the shim never handed out is passed to the real free untouched. */
#define _POSIX_C_SOURCE 200809L
#include "shim.h"
#include <errno.h>
#include <fcntl.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <unistd.h>

void *__real_malloc(size_t n);
void *__real_calloc(size_t n, size_t m);
void *__real_realloc(void *p, size_t n);
void __real_free(void *p);
void *__wrap_malloc(size_t n);
void *__wrap_calloc(size_t n, size_t m);
void *__wrap_realloc(void *p, size_t n);
void __wrap_free(void *p);
char *__wrap_strdup(const char *s);
ssize_t __wrap_getline(char **line, size_t *cap, FILE *fp);

static unsigned long fail_at, count;
static int fired, env_read;
static const char *log_path;

/* ---- the live set: slots hold a pointer, NULL (empty) or TOMB (deleted) ---- */
#define TOMB ((uintptr_t)1)
static uintptr_t *slots;
static size_t nslots, nused, nlive; /* nused counts live + tombstones */

static size_t hash(uintptr_t p, size_t mask)
{
    uint64_t h = (uint64_t)p * 0x9E3779B97F4A7C15ULL;
    return (size_t)(h >> 20) & mask;
}

static void set_insert_raw(uintptr_t *tab, size_t n, uintptr_t p)
{
    size_t i = hash(p, n - 1);
    while (tab[i] && tab[i] != TOMB) i = (i + 1) & (n - 1);
    tab[i] = p;
}

static void set_add(void *vp)
{
    uintptr_t p = (uintptr_t)vp;
    if (2 * (nused + 1) > nslots) { /* grow (or clear tombstones) at half load */
        size_t n = nslots ? nslots : 1024;
        while (2 * (nlive + 1) > n / 2) n *= 2;
        uintptr_t *tab = __real_calloc(n, sizeof *tab);
        if (!tab) abort();
        for (size_t i = 0; i < nslots; i++)
            if (slots[i] && slots[i] != TOMB) set_insert_raw(tab, n, slots[i]);
        __real_free(slots);
        slots = tab, nslots = n, nused = nlive;
    }
    set_insert_raw(slots, nslots, p);
    nused++, nlive++;
}

/* Remove p; returns 0 if the shim did not hand it out. */
static int set_remove(void *vp)
{
    uintptr_t p = (uintptr_t)vp;
    if (!nslots) return 0;
    size_t i = hash(p, nslots - 1);
    while (slots[i]) {
        if (slots[i] == p) {
            slots[i] = TOMB;
            nlive--;
            return 1;
        }
        i = (i + 1) & (nslots - 1);
    }
    return 0;
}

/* ---- the failure --------------------------------------------------------- */
static void read_env(void)
{
    env_read = 1;
    const char *k = getenv("PC_OOM_FAIL_AT");
    if (k && *k) fail_at = strtoul(k, NULL, 10);
    log_path = getenv("PC_OOM_LOG");
}

/* Count one allocation; 1 if it is to fail. */
static int should_fail(void)
{
    if (!env_read) read_env();
    count++;
    if (fail_at && count == fail_at) {
        fired = 1;
        if (log_path) {
            int fd = open(log_path, O_WRONLY | O_CREAT | O_APPEND, 0644);
            if (fd >= 0) {
                char buf[48];
                int len = snprintf(buf, sizeof buf, "fired %lu\n", count);
                if (write(fd, buf, (size_t)len) < 0) { /* nothing to do */ }
                close(fd);
            }
        }
        errno = ENOMEM;
        return 1;
    }
    return 0;
}

void pc_oom_arm(unsigned long k)
{
    env_read = 1;
    fail_at = k;
    count = 0;
    fired = 0;
}

void pc_oom_disarm(void) { fail_at = 0; }
int pc_oom_fired(void) { return fired; }
unsigned long pc_oom_count(void) { return count; }
long pc_oom_live(void) { return (long)nlive; }

/* ---- the wrapped functions ----------------------------------------------- */
void *__wrap_malloc(size_t n)
{
    if (should_fail()) return NULL;
    void *p = __real_malloc(n ? n : 1);
    if (p) set_add(p);
    return p;
}

void *__wrap_calloc(size_t n, size_t m)
{
    if (should_fail()) return NULL;
    if (m && n > SIZE_MAX / m) {
        errno = ENOMEM;
        return NULL;
    }
    void *p = __real_calloc(n ? n : 1, m ? m : 1);
    if (p) set_add(p);
    return p;
}

void *__wrap_realloc(void *old, size_t n)
{
    if (should_fail()) return NULL; /* the old block stays valid, as realloc's */
    int ours = old && set_remove(old);
    void *p = __real_realloc(old, n ? n : 1);
    if (!p) {
        if (ours) set_add(old);
        return NULL;
    }
    if (ours || !old) set_add(p);
    return p;
}

void __wrap_free(void *p)
{
    if (!p) return;
    set_remove(p);
    __real_free(p);
}

char *__wrap_strdup(const char *s)
{
    size_t n = strlen(s) + 1;
    char *d = __wrap_malloc(n);
    if (d) memcpy(d, s, n);
    return d;
}

/* getline(3) on the shim's realloc: the buffer grows by doubling, and a
 * failed growth returns -1 with errno ENOMEM, the buffer still valid. */
ssize_t __wrap_getline(char **line, size_t *cap, FILE *fp)
{
    if (!line || !cap || !fp) {
        errno = EINVAL;
        return -1;
    }
    size_t len = 0;
    for (;;) {
        if (!*line || len + 2 > *cap) {
            size_t nc = *line && *cap ? 2 * *cap : 120;
            while (nc < len + 2) nc *= 2;
            char *nb = __wrap_realloc(*line, nc);
            if (!nb) {
                errno = ENOMEM;
                return -1;
            }
            *line = nb, *cap = nc;
        }
        int c = getc(fp);
        if (c == EOF) break;
        (*line)[len++] = (char)c;
        if (c == '\n') break;
    }
    (*line)[len] = '\0';
    return len ? (ssize_t)len : -1;
}
