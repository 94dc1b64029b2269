#!/bin/sh
# dist.sh -- make dist: the archive to cite and to check a rebuild against.
#   NAME = pantograph-narx-VERSION-COMMIT; OUT/NAME.tar.gz holds
#     NAME/...                   the committed source (git archive of HEAD)
#     NAME/COMMIT                the commit, for a build outside git
#     NAME/dist/report.pdf       the built report
#     NAME/dist/results/...      every result file as built (the reference)
#     NAME/dist/results.sha256   a checksum line per result file, after a
#                                header naming the version, the commit and the
#                                OpenBLAS version and core type they were built with
# Each checksum is that of the file without its "# commit:" line: make
# recomputes a result only when its code or inputs change, so a result made
# at an earlier commit with the same code keeps that commit, where a rebuild
# says the archive's.
# Usage: dist.sh [--allow-dirty] [--out DIR]   (make dist: no options, DIR build/dist)
# --allow-dirty (the tests only) archives a tree with uncommitted changes; its
# name then says "-dirty" and its source is HEAD's, not the tree's.
set -eu
allow=0 out=build/dist
while [ $# -gt 0 ]; do
    case $1 in
    --allow-dirty) allow=1 ;;
    --out) out=$2; shift ;;
    *) echo "dist.sh: unknown option '$1'" >&2; exit 2 ;;
    esac
    shift
done
die() { echo "make dist: $*" >&2; exit 1; }
top=$(git rev-parse --show-toplevel 2>/dev/null) || die "needs a git clone (an archive is made from its commit)"
[ "$(cd "$top" && pwd -P)" = "$(pwd -P)" ] || die "run it at the top of the clone"
version=$(cat VERSION)
commit=$(sh tools/commit.sh)
case $commit in
*-dirty) [ "$allow" = 1 ] || die "the tree has uncommitted changes ($commit): commit them first" ;;
esac
[ -f paper/report.pdf ] || die "no paper/report.pdf: run make paper"
[ -d results ] || die "no results/: run make paper"
# Every result must come from programs built from committed source of this
# version, and all of one OpenBLAS version and core type.
mkdir -p "$out"
list=$out/files.tmp
find results -type f ! -name '*.tmp' | LC_ALL=C sort > "$list"
# One pass over every file with a provenance header: its commit, version and
# kernels (prov_kernels' fields).
tr '\n' '\0' < "$list" | xargs -0 awk -v ver="$version" '
    FNR == 1 { if (f != "") out(); f = FILENAME; prov = $0 ~ /^# program: /; c = v = k = o = "" }
    prov && /^# commit: / { c = $3 } prov && /^# version: / { v = $3 }
    prov && /^# openblas_version: / { o = $3 } prov && /^# openblas_core: / { k = $3 }
    function out() { if (!prov) return
        if (c == "" || c == "unknown" || c ~ /-dirty$/) printf "dirty\t%s\t%s\n", f, c
        if (v != ver) printf "version\t%s\t%s\n", f, v
        printf "kernels\t%s/%s\n", (o == "" ? "?" : o), (k == "" ? "?" : k) }
    END { if (f != "") out() }' > "$out/prov.tmp"
ndirty=$(grep -c '^dirty' "$out/prov.tmp" || :)
nver=$(grep -c '^version' "$out/prov.tmp" || :)
grep '^dirty' "$out/prov.tmp" | head -n 3 | cut -f2,3 | sed 's/^/  /; s/\t/: commit /' >&2
if [ "$ndirty" -gt 0 ] && [ "$allow" != 1 ]; then
    rm -f "$list" "$out/prov.tmp"
    die "$ndirty result files were made by programs built from a modified tree; an archive holds only results of committed source: run make clean && make paper, then make dist"
fi
if [ "$nver" -gt 0 ]; then rm -f "$list" "$out/prov.tmp"; die "$nver result files do not say version $version: run make paper"; fi
kinds=$(sed -n 's/^kernels\t//p' "$out/prov.tmp" | sort -u)
rm -f "$out/prov.tmp"
[ "$(printf '%s\n' "$kinds" | wc -l)" -eq 1 ] || { rm -f "$list"; die "results/ mixes OpenBLAS core types ($(echo $kinds)): run make paper"; }
nfiles=$(wc -l < "$list")
name=pantograph-narx-$version-$commit
stage=$out/$name
rm -rf "$stage" && mkdir -p "$stage"
git archive --format=tar --prefix="$name/" HEAD | tar -x -C "$out"
printf '%s\n' "${commit%-dirty}" > "$stage/COMMIT"
mkdir -p "$stage/dist"
cp paper/report.pdf "$stage/dist/report.pdf"
tar -cf - -T "$list" | tar -x -C "$stage/dist"
{
    echo "# results.sha256 -- every result file of $name (tools/dist.sh)"
    echo "# version: $version"
    echo "# commit: $commit"
    echo "# openblas_version: ${kinds%/*}"
    echo "# openblas_core: ${kinds#*/}"
    echo "# files: $nfiles"
    echo "# each checksum: sha256 of the file without its '# commit:' line; make verify compares"
    echo "# a rebuild with it (bit identical for the same OpenBLAS version and core type,"
    echo "# the contract of experiments/rounding-sensitivity/tolerance.tsv otherwise)"
    perl tools/checksums.pl - < "$list"
} > "$stage/dist/results.sha256"
rm -f "$list"
# A reproducible archive: names sorted, the commit's time, no owner.
when=$(git log -1 --format=%ct HEAD)
tar --sort=name --mtime="@$when" --owner=0 --group=0 --numeric-owner -C "$out" -cf - "$name" |
    gzip -n > "$out/$name.tar.gz.tmp"
mv "$out/$name.tar.gz.tmp" "$out/$name.tar.gz"
rm -rf "$stage"
echo "  dist: $out/$name.tar.gz ($(du -k "$out/$name.tar.gz" | cut -f1) KiB: the source, COMMIT, dist/report.pdf, dist/results/ and dist/results.sha256 of $nfiles result files, OpenBLAS $kinds)"
