/* pc_build.c -- the build stamp behind pc_build.h.  Compiled into libpc.a with
 * the defaults below, and once per program by the Makefile's link rules with
 * the version and commit defined (see pc_build.h for why at link time).
 * Nothing else belongs in this file: an archive member is pulled in whole, so
 * a second symbol here would clash with the per-program stamp. */
#include "pc_build.h"

#ifndef PC_BUILD_VERSION
#define PC_BUILD_VERSION "unknown"
#endif
#ifndef PC_BUILD_COMMIT
#define PC_BUILD_COMMIT "unknown"
#endif

const char *pc_build_version(void) { return PC_BUILD_VERSION; }

const char *pc_build_commit(void) { return PC_BUILD_COMMIT; }
