/* shim.h -- the failure-injection allocator (SQLite's way) linked into the
 * out-of-memory tests: with -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc,
 * --wrap=free,--wrap=strdup,--wrap=getline every allocation made by the
 * package's own code (library, command-line library, tools, test) goes
 * through shim.c, which counts the allocations, keeps the set of live blocks,
 * and can make the k-th allocation from a given moment fail (NULL, errno
 * ENOMEM).  getline is replaced by an equivalent built on the shim's realloc,
 * so that its buffer growth is an allocation like any other.  Allocations
 * inside the C library itself (fopen's FILE, stdio buffers) and OpenBLAS are
 * not seen.
 *
 * In a tool, the environment sets the failure: PC_OOM_FAIL_AT=k fails the
 * k-th allocation of the process, and PC_OOM_LOG=FILE, if set, gets the line
 * "fired k" when it happened (so a test can tell a clean failure from a run
 * that never reached the k-th allocation). */
#ifndef PC_OOM_SHIM_H
#define PC_OOM_SHIM_H

#include <stddef.h>

/* Fail the k-th allocation from now on (k >= 1); k = 0 fails none.  Resets
 * the count and the fired flag. */
void pc_oom_arm(unsigned long k);

/* Stop failing allocations (the count goes on). */
void pc_oom_disarm(void);

/* 1 if the armed failure has happened since pc_oom_arm. */
int pc_oom_fired(void);

/* Allocations (malloc, calloc, realloc, strdup, getline growth) since
 * pc_oom_arm. */
unsigned long pc_oom_count(void);

/* Number of blocks the shim has handed out and not yet seen freed. */
long pc_oom_live(void);

#endif
