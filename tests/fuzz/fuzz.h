/* fuzz.h -- shared pieces of the fuzz harnesses (tests/fuzz/fuzz_NAME.c):
 * each harness defines LLVMFuzzerTestOneInput for one reader of outside input
 * and checks that reader's contract on every input.  A harness is linked
 * either with libFuzzer (`make fuzz`, clang, ASan + UBSan) or with replay.c,
 * a main() that feeds it the files of its corpus tests/fuzz/NAME/ (`make
 * check`, the ordinary build).  An invariant that does not hold aborts, which
 * libFuzzer reports as a crash and the replay as a failing file. */
#ifndef PC_FUZZ_H
#define PC_FUZZ_H

#define _POSIX_C_SOURCE 200809L
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* Abort with the failed condition when `cond` is false. */
#define FUZZ_CHECK(cond)                                                              \
    do {                                                                              \
        if (!(cond)) {                                                                \
            fprintf(stderr, "fuzz: %s:%d: invariant failed: %s\n", __FILE__, __LINE__, \
                    #cond);                                                           \
            abort();                                                                  \
        }                                                                             \
    } while (0)

/* The input as a read-only stream (an empty input as an empty file); NULL if
 * the stream cannot be made, which the harness treats as nothing to do. */
static inline FILE *fuzz_stream(const uint8_t *data, size_t size)
{
    if (size == 0) return fopen("/dev/null", "r");
    return fmemopen((void *)data, size, "r");
}

/* A copy of the input with a terminating NUL (the caller frees it). */
static inline char *fuzz_string(const uint8_t *data, size_t size)
{
    char *s = malloc(size + 1);
    if (!s) abort();
    memcpy(s, data, size);
    s[size] = '\0';
    return s;
}

/* An error message is one non-empty line. */
static inline int fuzz_one_line(const char *err)
{
    return err[0] != '\0' && strchr(err, '\n') == NULL;
}

#endif
