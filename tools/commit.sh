#!/bin/sh
# commit.sh -- print which commit the source tree in the current directory is:
#   a git clone (this directory its top level): `git describe --dirty --always`
#     ("5d38383", or "5d38383-dirty" with uncommitted changes to tracked files);
#   an archive made by make dist: the commit in its COMMIT file;
#   otherwise the environment variable PC_COMMIT, or "unknown".
# The top-level test keeps an archive unpacked inside some other clone (make
# verify unpacks into build/) from taking that clone's commit.
top=$(git rev-parse --show-toplevel 2>/dev/null) || top=
if [ -n "$top" ] && [ "$(cd "$top" && pwd -P)" = "$(pwd -P)" ]; then
    git describe --dirty --always
elif [ -f COMMIT ]; then
    head -n 1 COMMIT
elif [ -n "${PC_COMMIT:-}" ]; then
    printf '%s\n' "$PC_COMMIT"
else
    echo unknown
fi
