/* pc_build.h -- which source built this program: the package version (the
 * file VERSION) and the commit it was built from, fixed when the program is
 * linked, so that a binary copied anywhere still says where it came from.
 *
 * How it is fixed: every link rule of the Makefile compiles pc_build.c once
 * more with PC_BUILD_VERSION and PC_BUILD_COMMIT defined and links that
 * object before libpc.a, whose own copy (defaults "unknown") is then never
 * pulled in.  The stamp is not a make prerequisite: a program is relinked
 * only when its code changes, so a new commit that leaves the code alone
 * recomputes no result, and a program says the commit of the tree it was last
 * linked from (the source that built it). */
#ifndef PC_BUILD_H
#define PC_BUILD_H

/* The package version, e.g. "1.0.0" ("unknown" when linked without a stamp). */
const char *pc_build_version(void);

/* `git describe --dirty --always` of the tree the program was linked from
 * (an archive made by make dist: the commit it was made from), e.g. "5d38383"
 * or "5d38383-dirty" when the tree had uncommitted changes; "unknown" when
 * linked without a stamp or built outside a clone and an archive. */
const char *pc_build_commit(void);

#endif
