/* pc_locale.h -- the C locale for the library's own numbers.  A program that
 * links libpc may call setlocale (a comma-decimal LC_NUMERIC, say); every
 * number the library parses (pc_parse_double, hence every reader) or prints
 * (saved models, metrics files, report macros, messages) is nevertheless in
 * the C locale's form ("0.5", never "0,5"), so that a file written under one
 * locale reads back under any other.  The switch is per thread (uselocale)
 * and costs a pointer store; the program's own locale is untouched. */
#ifndef PC_LOCALE_H
#define PC_LOCALE_H

/* The locale in force before pc_locale_c_begin, to hand back. */
typedef struct {
    void *saved; /* the previous locale_t of the thread */
    int active;  /* 0 if the C locale could not be made (out of memory): the
                    thread's locale was left as it was */
} pc_locale_saved;

/* Make the calling thread use the C locale until pc_locale_c_end. */
pc_locale_saved pc_locale_c_begin(void);

/* Give the thread back the locale pc_locale_c_begin found. */
void pc_locale_c_end(pc_locale_saved s);

#endif
