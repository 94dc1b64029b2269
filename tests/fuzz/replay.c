/* replay.c -- the main() that stands in for libFuzzer in the ordinary build:
 * each argument is a corpus file, fed once to the harness linked with it.
 * The file being replayed is named on stderr first, so a crash or a failed
 * invariant points at its input.  Prints "replayed N files" and exits 0 when
 * every file went through. */
#include "fuzz.h"

int main(int argc, char **argv)
{
    int n = 0;
    for (int i = 1; i < argc; i++) {
        FILE *fp = fopen(argv[i], "rb");
        if (!fp) {
            fprintf(stderr, "replay: %s: cannot open\n", argv[i]);
            return 2;
        }
        size_t cap = 4096, len = 0, got;
        uint8_t *buf = malloc(cap);
        if (!buf) return 2;
        while ((got = fread(buf + len, 1, cap - len, fp)) > 0) {
            len += got;
            if (len == cap) {
                uint8_t *nb = realloc(buf, cap *= 2);
                if (!nb) return 2;
                buf = nb;
            }
        }
        int bad = ferror(fp);
        fclose(fp);
        if (bad) {
            fprintf(stderr, "replay: %s: read error\n", argv[i]);
            return 2;
        }
        fprintf(stderr, "replay: %s\n", argv[i]);
        /* An exact-size copy, so that a read past the input is caught by
         * the sanitizer build as it would be under libFuzzer. */
        uint8_t *exact = malloc(len ? len : 1);
        if (!exact) return 2;
        memcpy(exact, buf, len);
        free(buf);
        LLVMFuzzerTestOneInput(exact, len);
        free(exact);
        n++;
    }
    printf("replayed %d files\n", n);
    return 0;
}
