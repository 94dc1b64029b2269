#!/bin/sh
# test_make.sh -- what the Makefile itself promises, checked with make -n on
# the tree make check has just built:
#   - the experiments' rules.mk files may be read in any order: read in name
#     order and in reverse (RULES_ORDER=reverse), make sees the same rules,
#     prerequisites and commands (make -Bpn; the database's lines compared with
#     their words sorted, since the lists rules.mk files append to, MACROS,
#     TABLES, CHECK_DEPS, are used as sets; every command compared whole);
#   - a change of CFLAGS, CC or LDFLAGS recompiles every object of the library
#     and the command-line library, the flags it was built with recompile none,
#     and make -n leaves the flags stamp alone;
#   - a make without grouped targets (GNU make < 4.3) stops with one line.
# The sub-makes inherit make check's variables (SAN=1 and the like, through
# MAKEFLAGS) but not its job server.
set -u
B=${B:-build}
T=$(mktemp -d) || exit 1
trap 'rm -rf "$T"' EXIT
pass() { echo "PASS $*"; }
fail() { echo "FAIL $*"; }
MAKEFLAGS=$(printf '%s\n' "${MAKEFLAGS:-}" | sed 's/--jobserver-[a-z]*=[^ ]*//g')
# A sub-make, even when this test is run by hand: a top-level make with SAN=1
# would empty the sanitizer reports directory of the run this test is part of.
MAKELEVEL=${MAKELEVEL:-1}
export MAKEFLAGS MAKELEVEL
MAKE=${MAKE:-make}
m() { "$MAKE" --no-print-directory "$@"; }

# Order of the rules.mk files.
goals="all paper check results/calibrate/chosen.tsv results/elman-starts/runs.tsv $B/rounding/runs.tsv"
norm() {
    perl -ne 'chomp; $db = 1 if /^# Make data base/;
        if (!$db) { print "C $_\n"; next }
        next if /^#/ || /^\s*$/ || /RULES_ORDER|MAKEOVERRIDES|MAKEFLAGS|^-\*-command-variables/;
        print "D ", join(" ", sort split " "), "\n";' "$1" | LC_ALL=C sort
}
for o in name reverse; do
    # shellcheck disable=SC2086
    m -Bpn RULES_ORDER=$o $goals > "$T/db-$o.txt" 2> "$T/err-$o.txt"
    echo $? > "$T/rc-$o"
    norm "$T/db-$o.txt" > "$T/norm-$o.txt"
done
rc=$(cat "$T/rc-name")/$(cat "$T/rc-reverse")
n=$(grep -c '^C ' "$T/norm-name.txt")
if [ "$rc" != 0/0 ] || [ "$n" -lt 100 ]; then
    fail "rules_mk_order_dry_runs got=rc:$rc,commands:$n want=rc:0/0,commands>=100 ($(head -n 1 "$T/err-name.txt" "$T/err-reverse.txt" | tr '\n' ' '))"
elif d=$(diff "$T/norm-name.txt" "$T/norm-reverse.txt" | grep -c '^[<>]'); [ "$d" -ne 0 ]; then
    fail "rules_mk_order_irrelevant got=$d differing lines want=0 (first: $(diff "$T/norm-name.txt" "$T/norm-reverse.txt" | grep -m1 '^[<>]' | cut -c1-160))"
else
    pass "rules_mk_order_irrelevant commands=$n database_lines=$(wc -l < "$T/norm-name.txt")"
fi

# The flags stamp.
want=$(ls src/*/*.c | grep -vc '^src/tools/')
compiles() { m -n all "$@" 2> /dev/null | grep -c ' -c src/[a-z]*/pc_[a-z]*\.c -o [^ ]*/obj/'; }
got=$(compiles)
[ "$got" -eq 0 ] && pass "flags_unchanged_rebuild_nothing got=$got" \
    || fail "flags_unchanged_rebuild_nothing got=$got want=0 compiled objects"
cp "$B/flags.txt" "$T/flags.before" 2> /dev/null || : > "$T/flags.before"
for change in "CFLAGS=-O1" "CC=cc -DPC_FLAGS_TEST" "LDFLAGS=-Wl,-O1"; do
    got=$(compiles "$change")
    name=flags_change_rebuilds_$(printf '%s' "${change%%=*}" | tr 'A-Z' 'a-z')
    [ "$got" -eq "$want" ] && pass "$name got=$got" || fail "$name got=$got want=$want compiled objects"
done
cmp -s "$T/flags.before" "$B/flags.txt" && pass flags_dry_run_leaves_stamp \
    || fail "flags_dry_run_leaves_stamp ($B/flags.txt changed under make -n)"
got=$(compiles)
[ "$got" -eq 0 ] && pass "flags_unchanged_after_dry_runs got=$got" \
    || fail "flags_unchanged_after_dry_runs got=$got want=0 compiled objects"

# A make without grouped targets: .FEATURES emptied on the command line
# stands for it.
out=$(m -n .FEATURES= all 2>&1); rc=$?
lines=$(printf '%s\n' "$out" | wc -l)
if [ $rc -ne 0 ] && [ "$lines" -eq 1 ] && printf '%s\n' "$out" | grep -q 'GNU make 4.3 or newer is needed'; then
    pass old_make_one_error_line
else
    fail "old_make_one_error_line got=rc:$rc,lines:$lines want=rc:!0,lines:1 ($(printf '%s' "$out" | head -n 1 | cut -c1-120))"
fi
