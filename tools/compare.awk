# compare.awk -- compare a result file B (a rebuild) with A (the reference)
# number by number, as the reproducibility contract does (README, "Checking a
# rebuild"): the provenance lines that name the build (# version:, # commit:,
# # openblas_version:, # openblas_core:, # openblas_threads:) are left out,
# every other line must have the same text around its numbers, and each
# number of B must lie within ATOL + RTOL * max(|a|, |b|) of A's.
# Usage: awk -v atol=ATOL -v rtol=RTOL -f tools/compare.awk A B
#    or: awk -v batch=1 -f tools/compare.awk < PAIRS, PAIRS holding lines
#        "A<TAB>B<TAB>ATOL<TAB>RTOL<TAB>LABEL" (one process for many files)
# Prints one line per pair, tab-separated (batch mode: LABEL first):
#   STATUS  MAX_ABS  MAX_REL  N_NUMBERS  N_BEYOND  WHERE
# STATUS: "same" (every line equal), "within" (numbers differ, none beyond the
# tolerance), "beyond" (some number beyond it) or "text" (the files differ in
# something other than numbers: a word, a line count; no tolerance applies);
# WHERE: the first line beyond the tolerance or differing in text ("-" if none).
function prov(l) { return l ~ /^#[ \t]+(version|commit|openblas_version|openblas_core|openblas_threads): / }
# split line l into its numbers (num[1..n]) and the text between them (txt[0..n])
function tokens(l, num, txt,    n, rest) {
    n = 0
    rest = l
    while (match(rest, /[-+]?([0-9]+[.]?[0-9]*|[.][0-9]+)([eE][-+]?[0-9]+)?/)) {
        txt[n] = substr(rest, 1, RSTART - 1)
        num[++n] = substr(rest, RSTART, RLENGTH)
        rest = substr(rest, RSTART + RLENGTH)
    }
    txt[n] = rest
    return n
}
function next_data(file,    l, r) {
    while ((r = (getline l < file)) > 0) {
        lineno[file]++
        if (!prov(l)) return l
    }
    return r < 0 ? "\001error" : "\001eof"
}
function compare(fa, fb, atol, rtol,    status, maxabs, maxrel, nnum, nbeyond, where, la, lb, n, m, i, bad, a, b, d, s, t, na, nb, ta, tb) {
    lineno[fa] = lineno[fb] = 0
    status = "same"; maxabs = 0; maxrel = 0; nnum = 0; nbeyond = 0; where = "-"
    while (1) {
        la = next_data(fa); lb = next_data(fb)
        if (la == "\001error" || lb == "\001error") { status = "text"; where = "cannot read"; break }
        if (la == "\001eof" && lb == "\001eof") break
        if (la == "\001eof" || lb == "\001eof") {
            status = "text"; where = "line " lineno[fb] ": " (la == "\001eof" ? "extra lines" : "missing lines")
            break
        }
        if (la == lb) { nnum += tokens(la, na, ta); continue }
        n = tokens(la, na, ta); m = tokens(lb, nb, tb)
        bad = n != m
        for (i = 0; !bad && i <= n; i++) if (ta[i] != tb[i]) bad = 1
        if (bad) { status = "text"; where = "line " lineno[fb] ": " substr(lb, 1, 120); break }
        for (i = 1; i <= n; i++) {
            nnum++
            if (na[i] == nb[i]) continue
            a = na[i] + 0; b = nb[i] + 0
            d = a - b; if (d < 0) d = -d
            s = a < 0 ? -a : a; t = b < 0 ? -b : b; if (t > s) s = t
            if (d > maxabs) maxabs = d
            if (s > 0 && d / s > maxrel) maxrel = d / s
            if (status == "same") status = "within"
            if (d > atol + rtol * s) {
                nbeyond++
                if (where == "-") where = "line " lineno[fb] ": " na[i] " -> " nb[i]
            }
        }
    }
    close(fa); close(fb)
    if (status == "within" && nbeyond) status = "beyond"
    return sprintf("%s\t%.3g\t%.3g\t%d\t%d\t%s", status, maxabs, maxrel, nnum, nbeyond, where)
}
BEGIN {
    if (batch) {
        FS = "\t"
        while ((getline line) > 0) {
            split(line, f, "\t")
            print f[5] "\t" compare(f[1], f[2], f[3] + 0, f[4] + 0)
        }
        exit 0
    }
    if (ARGC != 3) { print "usage: awk -v atol=A -v rtol=R -f compare.awk A B" > "/dev/stderr"; exit 2 }
    print compare(ARGV[1], ARGV[2], atol + 0, rtol + 0)
    exit 0
}
