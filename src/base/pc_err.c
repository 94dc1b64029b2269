/* pc_err.c -- messages for the error codes of pc_err.h, and pc_err_set (numbers
 * formatted in the C locale, pc_locale.h). */
#include "pc_err.h"
#include "pc_locale.h"
#include <stdarg.h>
#include <stdio.h>

const char *pc_strerror(int code)
{
    switch (code) {
    case PC_OK: return "success";
    case PC_EINVAL: return "invalid argument";
    case PC_ENOMEM: return "out of memory";
    case PC_EIO: return "input/output error";
    case PC_EPARSE: return "not a well-formed number";
    case PC_ENUMERIC: return "numerical failure";
    case PC_ESHORT: return "too few samples";
    default: return "unknown error";
    }
}

void pc_err_set(char *err, size_t errlen, const char *fmt, ...)
{
    if (!err || errlen == 0) return;
    va_list ap;
    va_start(ap, fmt);
    pc_locale_saved loc = pc_locale_c_begin(); /* numbers in messages as in files */
    vsnprintf(err, errlen, fmt, ap);
    pc_locale_c_end(loc);
    va_end(ap);
}
