/* pc_err.h -- error codes shared by every module of the pantograph-catenary
 * package.  Every fallible routine returns 0 on success or one of the negative
 * codes below; pc_strerror() turns a code into a sentence for a message. */
#ifndef PC_ERR_H
#define PC_ERR_H

#include <stddef.h>

enum {
    PC_OK = 0,        /* success */
    PC_EINVAL = -1,   /* an argument or parameter is out of its valid range */
    PC_ENOMEM = -2,   /* an allocation failed */
    PC_EIO = -3,      /* a file could not be opened, read or written */
    PC_EPARSE = -4,   /* a text field is not a well-formed number */
    PC_ENUMERIC = -5, /* a numerical failure (non-finite value, not positive definite) */
    PC_ESHORT = -6    /* an input has fewer samples than the task needs */
};

/* A static English sentence describing the error code `code`. */
const char *pc_strerror(int code);

/* Format a message into err[errlen] (printf-style); a no-op when err is NULL
 * or errlen is 0.  The readers' way of saying what went wrong. */
void pc_err_set(char *err, size_t errlen, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

#endif
