#!/bin/sh
# test_version.sh -- one version everywhere and provenance fixed at build time:
# VERSION is the one source of the version, and CITATION.cff, the README's
# BibTeX entry, the report's title block, `pcsim --version` / `pcfit
# --version` and the provenance lines of every output repeat it; the commit is
# fixed when a program is linked (a copy run elsewhere, with a misleading
# environment, says the same); the OpenBLAS version and core type in use are in
# --version, in every provenance header and in the report's build block, and
# results/ holds results of one core type only.
set -u
B=${B:-build}
PCSIM=${PCSIM:-$B/bin/pcsim}
PCFIT=${PCFIT:-$B/bin/pcfit}
T=$(mktemp -d) || exit 1
trap 'rm -rf "$T"' EXIT
pass() { echo "PASS $*"; }
fail() { echo "FAIL $*"; }
check() { name=$1; shift; if "$@"; then pass "$name"; else fail "$name"; fi; }
field() { sed -n "s/^$1: //p" "$2" | head -n 1; }

v=$(cat VERSION 2>/dev/null)
check "version_file_format got='$v' want=MAJOR.MINOR.PATCH" \
    sh -c 'printf "%s\n" "$1" | grep -Eqx "[0-9]+\.[0-9]+\.[0-9]+"' - "$v"
[ "$(wc -l < VERSION)" -eq 1 ] && pass version_file_one_line || fail version_file_one_line
cff=$(sed -n 's/^version: *"\{0,1\}\([^"]*\)"\{0,1\} *$/\1/p' CITATION.cff)
check "version_citation_cff got=$cff want=$v" [ "$cff" = "$v" ]
# The README's BibTeX entry of the package: its version field and its note.
bib=$(awk '/^```bibtex/ {on = 1; next} /^```/ {on = 0} on' README.md)
bv=$(printf '%s\n' "$bib" | sed -n 's/^ *version *= *{\(.*\)},* *$/\1/p' | head -n 1)
check "version_readme_bibtex got=$bv want=$v" [ "$bv" = "$v" ]
bn=$(printf '%s\n' "$bib" | sed -n 's/^ *note *= *{Version \([^;]*\);.*/\1/p' | head -n 1)
check "version_readme_bibtex_note got=$bn want=$v" [ "$bn" = "$v" ]
by=$(printf '%s\n' "$bib" | sed -n '/@software/,/^}/s/^ *year *= *{\(.*\)},* *$/\1/p')
cy=$(sed -n 's/^date-released: *"\{0,1\}\([0-9]\{4\}\).*/\1/p' CITATION.cff)
check "version_readme_bibtex_year got=$by want=$cy (CITATION.cff date-released)" [ -n "$by" -a "$by" = "$cy" ]
# The paper's entry in the README is paper/references.bib's, character for character.
printf '%s\n' "$bib" | awk '/^@inproceedings\{Zhang2013,/ {on = 1} on {print} on && /^}/ {exit}' > "$T/readme-zhang"
awk '/^@inproceedings\{Zhang2013,/ {on = 1} on {print} on && /^}/ {exit}' paper/references.bib > "$T/bib-zhang"
check version_readme_paper_entry_is_references_bib sh -c '[ -s "$1" ] && cmp -s "$1" "$2"' - "$T/readme-zhang" "$T/bib-zhang"

# ---- --version ----
for p in pcsim pcfit; do
    eval bin=\$$(echo "$p" | tr a-z A-Z)
    if ! "$bin" --version > "$T/$p.v" 2> "$T/$p.err"; then fail "version_${p}_exit $(head -c 200 "$T/$p.err")"; continue; fi
    l1=$(head -n 1 "$T/$p.v")
    check "version_${p}_first_line got='$l1' want='$p $v'" [ "$l1" = "$p $v" ]
    for k in commit openblas_version openblas_core openblas_coretype_variable openblas_threads openblas_config; do
        x=$(field "$k" "$T/$p.v")
        check "version_${p}_has_$k got='$x'" [ -n "$x" ]
    done
    th=$(field openblas_threads "$T/$p.v")
    check "version_${p}_one_thread got=$th" [ "$th" = 1 ]
done
# The commit is this tree's history (or the archive's COMMIT), never unknown here.
c=$(field commit "$T/pcsim.v")
c0=${c%-dirty}
if [ -f COMMIT ] && ! git rev-parse --git-dir > /dev/null 2>&1; then
    check "version_commit_is_the_archives got=$c want=$(head -n 1 COMMIT)" [ "$c" = "$(head -n 1 COMMIT)" ]
else
    check "version_commit_is_a_commit_of_this_repository got=$c" git cat-file -e "$c0^{commit}"
fi
# Fixed at build time: a copy of the binary run from another directory, with a
# misleading PC_COMMIT and no repository around it, says the same.
cp "$PCSIM" "$T/pcsim-copy"
(cd "$T" && PC_COMMIT=bogus GIT_DIR=/nonexistent ./pcsim-copy --version) > "$T/copy.v" 2>&1
cc=$(field commit "$T/copy.v")
check "version_commit_fixed_at_build got=$cc want=$c" [ "$cc" = "$c" ]
(cd "$T" && PC_COMMIT=bogus ./pcsim-copy --seed 3 --duration 0.05 -o rec.tsv) 2> /dev/null
cr=$(field '# commit' "$T/rec.tsv")
check "version_output_commit_fixed_at_build got=$cr want=$c" [ "$cr" = "$c" ]
# The core type: what OpenBLAS reports for the environment, pinned or not.
if [ "$(uname -m)" = x86_64 ]; then
    OPENBLAS_CORETYPE=Prescott "$PCSIM" --version > "$T/presc.v"
    pk=$(field openblas_core "$T/presc.v"); pv=$(field openblas_coretype_variable "$T/presc.v")
    check "version_core_pinned got=$pk/$pv want=Prescott/Prescott" [ "$pk/$pv" = Prescott/Prescott ]
    OPENBLAS_CORETYPE=Prescott "$PCSIM" --seed 3 --duration 0.05 -o "$T/presc.tsv"
    hk=$(field '# openblas_core' "$T/presc.tsv")
    check "version_output_core_pinned got=$hk want=Prescott" [ "$hk" = Prescott ]
fi
env -u OPENBLAS_CORETYPE "$PCSIM" --version > "$T/auto.v"
ak=$(field openblas_core "$T/auto.v"); av=$(field openblas_coretype_variable "$T/auto.v")
want=$(env -u OPENBLAS_CORETYPE "$B/blascore" | sed 's/.*; core //')
check "version_core_unset got=$ak/$av want=$want/unset" [ "$ak/$av" = "$want/unset" ]

# ---- the provenance header of an output and of a saved model ----
"$PCSIM" --seed 3 --duration 0.5 -o "$T/rec.tsv"
head -n 6 "$T/rec.tsv" | sed 's/: .*//' | tr '\n' ' ' > "$T/keys"
check "provenance_header_lines got=[$(cat "$T/keys")]" \
    [ "$(cat "$T/keys")" = "# program # version # commit # openblas_version # openblas_core # openblas_threads " ]
for k in version commit openblas_version openblas_core; do
    want=$(field "$k" "$T/pcsim.v"); [ "$k" = version ] && want=$v
    got=$(field "# $k" "$T/rec.tsv")
    check "provenance_header_${k}_as_version got='$got' want='$want'" [ "$got" = "$want" ]
done
"$PCFIT" --model arx --in-delays 2 --fb-delays 2 --seed 3 -m "$T/m.txt" "$T/rec.tsv" > "$T/fit.out" 2> "$T/fit.err"
for k in version commit openblas_version openblas_core openblas_threads; do
    got=$(field "# $k" "$T/m.txt")
    check "provenance_model_file_has_$k got='$got'" [ -n "$got" ]
done

# ---- the report and every result ----
P=results/macros/provenance.tex
mac() { sed -n "s/^\\\\newcommand{\\\\$1}{\(.*\)}$/\1/p" "$P"; }
if [ -f "$P" ]; then
    check "version_report_macro got=$(mac provVersion) want=$v" [ "$(mac provVersion)" = "$v" ]
    check "version_report_openblas_version got=$(mac provOpenBLASVersion)" [ "$(mac provOpenBLASVersion)" = "$(field openblas_version "$T/pcsim.v")" ]
    check version_report_title_and_build_block_use_the_macros \
        sh -c "grep -q 'provVersion' paper/report.tex && grep -q 'provOpenBLASCore' paper/provenance.tex"
    if [ -f paper/report.pdf ]; then
        pdftotext -l 1 paper/report.pdf "$T/p1.txt" 2> /dev/null
        check "version_report_first_page_says_version_$v" grep -q "Package version $v" "$T/p1.txt"
    fi
else
    fail "version_report_macro ($P missing: run make paper)"
fi
# Every result file with a provenance header carries this version and the
# OpenBLAS lines, and all of them one core type: the report's.
find results -type f ! -name '*.tmp' | sort > "$T/files"
n=0; nbad=0; : > "$T/cores"
while read -r f; do
    head -n 1 "$f" | grep -q '^# program: ' || continue
    n=$((n + 1))
    fv=$(field '# version' "$f"); fk=$(field '# openblas_core' "$f"); fo=$(field '# openblas_version' "$f")
    if [ "$fv" != "$v" ] || [ -z "$fk" ] || [ -z "$fo" ]; then
        nbad=$((nbad + 1)); [ "$nbad" -le 3 ] && echo "  $f: version='$fv' openblas_core='$fk' openblas_version='$fo'"
    fi
    printf '%s %s\n' "$fk" "$fo" >> "$T/cores"
done < "$T/files"
check "provenance_every_result_has_version_and_openblas files=$n bad=$nbad" [ "$n" -gt 0 -a "$nbad" -eq 0 ]
kinds=$(sort -u "$T/cores" | tr '\n' ',' | sed 's/,$//')
rk=$(sort -u "$T/cores" | head -n 1 | cut -d' ' -f1)
check "provenance_results_of_one_core_type got=[$kinds]" [ "$(sort -u "$T/cores" | wc -l)" -eq 1 -a -n "$rk" ]
[ -f "$P" ] && check "provenance_report_core_is_the_results got=$(mac provOpenBLASCore) want=$rk" [ -n "$rk" -a "$(mac provOpenBLASCore)" = "$rk" ]
