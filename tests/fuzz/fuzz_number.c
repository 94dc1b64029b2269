/* fuzz_number.c -- the number parsers.  pc_parse_double accepts exactly the
 * finite decimals of its grammar (checked by an independent scanner here),
 * gives strtod's value, and what it accepts survives a round trip through
 * "%.17g" bit for bit; pc_parse_u64 accepts exactly the digit strings up to
 * 2^64 - 1, with the value computed here digit by digit, and round-trips. */
#include "fuzz.h"
#include "pc_err.h"
#include "pc_io.h"
#include <inttypes.h>
#include <math.h>

/* The grammar of pc_io.h: [+-] digits [. digits] [(e|E) [+-] digits], at
 * least one mantissa digit, nothing else. */
static int decimal_syntax(const char *s)
{
    size_t i = 0, d = 0;
    if (s[i] == '+' || s[i] == '-') i++;
    while (s[i] >= '0' && s[i] <= '9') i++, d++;
    if (s[i] == '.') {
        i++;
        while (s[i] >= '0' && s[i] <= '9') i++, d++;
    }
    if (d == 0) return 0;
    if (s[i] == 'e' || s[i] == 'E') {
        i++;
        if (s[i] == '+' || s[i] == '-') i++;
        if (!(s[i] >= '0' && s[i] <= '9')) return 0;
        while (s[i] >= '0' && s[i] <= '9') i++;
    }
    return s[i] == '\0';
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *s = fuzz_string(data, size); /* an embedded NUL ends the string */
    double v = 2.385;
    int rc = pc_parse_double(s, &v);
    int syn = decimal_syntax(s);
    if (rc == PC_OK) {
        FUZZ_CHECK(syn);
        FUZZ_CHECK(isfinite(v));
        double ref = strtod(s, NULL);
        FUZZ_CHECK(memcmp(&ref, &v, sizeof v) == 0);
        char buf[64];
        snprintf(buf, sizeof buf, "%.17g", v);
        double w = 0.0;
        FUZZ_CHECK(pc_parse_double(buf, &w) == PC_OK && memcmp(&w, &v, sizeof v) == 0);
    } else {
        FUZZ_CHECK(rc == PC_EPARSE && v == 2.385);
        FUZZ_CHECK(!syn || !isfinite(strtod(s, NULL))); /* refused: bad syntax or overflow */
    }

    uint64_t u = 7, ref = 0;
    int ok = s[0] != '\0', over = 0;
    for (const char *p = s; *p && ok; p++) {
        if (*p < '0' || *p > '9') ok = 0;
        else if (ref > (UINT64_MAX - (uint64_t)(*p - '0')) / 10) over = 1;
        else ref = 10 * ref + (uint64_t)(*p - '0');
    }
    rc = pc_parse_u64(s, &u);
    if (rc == PC_OK) {
        FUZZ_CHECK(ok && !over && u == ref);
        char buf[32];
        snprintf(buf, sizeof buf, "%" PRIu64, u);
        uint64_t u2 = 0;
        FUZZ_CHECK(pc_parse_u64(buf, &u2) == PC_OK && u2 == u);
    } else {
        FUZZ_CHECK(rc == PC_EPARSE && u == 7);
        FUZZ_CHECK(!ok || over);
    }
    free(s);
    return 0;
}
