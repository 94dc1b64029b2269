/* pc_locale.c -- the C locale object behind pc_locale.h, made once. */
#define _POSIX_C_SOURCE 200809L
#include "pc_locale.h"
#include <locale.h>
#include <pthread.h>

static locale_t c_locale;
static pthread_once_t once = PTHREAD_ONCE_INIT;

static void make(void) { c_locale = newlocale(LC_ALL_MASK, "C", (locale_t)0); }

pc_locale_saved pc_locale_c_begin(void)
{
    pc_locale_saved s = {0, 0};
    pthread_once(&once, make);
    if (c_locale) {
        s.saved = (void *)uselocale(c_locale);
        s.active = s.saved != NULL;
    }
    return s;
}

void pc_locale_c_end(pc_locale_saved s)
{
    if (s.active) uselocale((locale_t)s.saved);
}
