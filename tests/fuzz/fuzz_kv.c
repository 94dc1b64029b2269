/* fuzz_kv.c -- the "key = value" reader (pc_io_kv_get_fp).  The input's first
 * line is the key (up to 64 bytes), the rest the file.  On success a finite
 * value; on failure one error line and the value untouched. */
#include "fuzz.h"
#include "pc_err.h"
#include "pc_io.h"
#include <math.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const uint8_t *nl = memchr(data, '\n', size);
    size_t klen = nl ? (size_t)(nl - data) : size;
    if (klen > 64) klen = 64;
    char *key = fuzz_string(data, klen);
    size_t off = nl ? (size_t)(nl - data) + 1 : size;
    FILE *fp = fuzz_stream(data + off, size - off);
    if (!fp) {
        free(key);
        return 0;
    }
    double v = 2.385;
    char err[256] = "";
    int rc = pc_io_kv_get_fp(fp, "fuzz.txt", key, &v, err, sizeof err);
    fclose(fp);
    if (rc == PC_OK) {
        FUZZ_CHECK(isfinite(v));
    } else {
        FUZZ_CHECK(rc == PC_EPARSE || rc == PC_EINVAL || rc == PC_EIO || rc == PC_ENOMEM);
        FUZZ_CHECK(fuzz_one_line(err) && v == 2.385);
    }
    free(key);
    return 0;
}
