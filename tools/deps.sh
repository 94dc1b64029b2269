#!/bin/sh
# deps.sh -- find (and, as root on Debian, install) what the package needs.
#   deps.sh check build   compiler + OpenBLAS headers and library
#   deps.sh check paper   gnuplot with cairolatex, pdflatex, latexmk, TikZ
#   deps.sh check fuzz    clang with libFuzzer and the sanitizer runtimes
#   deps.sh check bench   FANN (libfann-dev), for make bench's comparison
#   deps.sh install       apt-get update + install everything (root only)
# A check that finds something missing installs it when run as root on a
# Debian machine (saying what it installs: the README's `make paper` and
# `make check` call these checks, and `make bench` its own, so they set
# themselves up); otherwise it prints one line naming the Debian packages to
# install (make bench turns that line into "bench ... skipped: REASON").
set -u
BUILD_PKGS="gcc make libopenblas-dev"
PAPER_PKGS="gnuplot-nox texlive-latex-base texlive-latex-recommended texlive-pictures texlive-fonts-recommended latexmk"
BENCH_PKGS="libfann-dev"
EXTRA_PKGS="$BENCH_PKGS poppler-utils locales"
FUZZ_PKGS="clang libclang-rt-14-dev"
CC=${CC:-cc}

# Install the packages $1 (root on Debian only); returns 1 if that is not
# possible here.
try_install() {
    [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1 || return 1
    echo "deps: installing the Debian packages $1" >&2
    export DEBIAN_FRONTEND=noninteractive
    # make -j runs the build, report and fuzz checks side by side; apt-get
    # takes its lock without waiting, so the installs queue on a lock of
    # their own (util-linux flock, on every Debian machine).
    if command -v flock >/dev/null 2>&1; then
        flock "${TMPDIR:-/tmp}/pc-deps.lock" sh -c \
            'apt-get update -qq >/dev/null && apt-get install -y -qq --no-install-recommends "$@" >/dev/null' \
            sh $1
    else
        apt-get update -qq >/dev/null && apt-get install -y -qq --no-install-recommends $1 >/dev/null
    fi
}

check_build() {
    tmp=$(mktemp -d) || exit 1
    printf '#include <cblas.h>\nint main(void){double x=1;return (int)cblas_ddot(1,&x,1,&x,1)-1;}\n' > "$tmp/t.c"
    if ! command -v "$CC" >/dev/null 2>&1 || ! command -v make >/dev/null 2>&1; then
        missing="compiler"
    elif ! "$CC" "$tmp/t.c" -o "$tmp/t" -lopenblas >/dev/null 2>&1; then
        missing="OpenBLAS (cblas.h, -lopenblas)"
    else
        missing=""
    fi
    rm -rf "$tmp"
    if [ -n "$missing" ]; then
        [ "${1:-}" != retry ] && try_install "$BUILD_PKGS" && { check_build retry; return; }
        echo "deps: missing $missing; install the Debian packages: $BUILD_PKGS (as root: make deps)" >&2
        exit 1
    fi
}

check_paper() {
    missing=""
    for t in gnuplot pdflatex latexmk kpsewhich; do
        command -v $t >/dev/null 2>&1 || missing="$missing $t"
    done
    if [ -z "$missing" ]; then
        gnuplot -e 'set terminal' 2>&1 | grep -q cairolatex || missing="$missing gnuplot-cairolatex"
        for f in tikz.sty booktabs.sty url.sty hyperref.sty microtype.sty; do
            [ -n "$(kpsewhich $f)" ] || missing="$missing $f"
        done
    fi
    if [ -n "$missing" ]; then
        [ "${1:-}" != retry ] && try_install "$PAPER_PKGS" && { check_paper retry; return; }
        echo "deps: missing$missing; install the Debian packages: $PAPER_PKGS (as root: make deps)" >&2
        exit 1
    fi
}

check_fuzz() {
    tmp=$(mktemp -d) || exit 1
    printf '#include <stdint.h>\n#include <stddef.h>\nint LLVMFuzzerTestOneInput(const uint8_t *d, size_t n){(void)d;(void)n;return 0;}\n' > "$tmp/f.c"
    if ! command -v clang >/dev/null 2>&1 ||
       ! clang -fsanitize=fuzzer,address,undefined "$tmp/f.c" -o "$tmp/f" >/dev/null 2>&1; then
        rm -rf "$tmp"
        [ "${1:-}" != retry ] && try_install "$FUZZ_PKGS" && { check_fuzz retry; return; }
        echo "deps: missing clang with libFuzzer; install the Debian packages: $FUZZ_PKGS" >&2
        exit 1
    fi
    rm -rf "$tmp"
}

check_bench() {
    tmp=$(mktemp -d) || exit 1
    printf '#include <doublefann.h>\nint main(void){struct fann *a=fann_create_standard(3,1u,1u,1u);fann_destroy(a);return 0;}\n' > "$tmp/b.c"
    if ! "$CC" "$tmp/b.c" -o "$tmp/b" -ldoublefann -lm >/dev/null 2>&1; then
        rm -rf "$tmp"
        [ "${1:-}" != retry ] && try_install "$BENCH_PKGS" && { check_bench retry; return; }
        if [ "$(id -u)" != 0 ]; then why="not root, so not installed"
        elif ! command -v apt-get >/dev/null 2>&1; then why="no apt-get here"
        else why="apt-get could not install it"; fi
        echo "deps: FANN (doublefann.h, -ldoublefann) missing ($why); install the Debian package: $BENCH_PKGS" >&2
        exit 1
    fi
    rm -rf "$tmp"
}

case "${1:-}/${2:-}" in
check/build) check_build ;;
check/paper) check_paper ;;
check/fuzz) check_fuzz ;;
check/bench) check_bench ;;
install/*)
    if [ "$(id -u)" != 0 ] || ! command -v apt-get >/dev/null 2>&1; then
        echo "deps: run as root on Debian, or install: $BUILD_PKGS $PAPER_PKGS $EXTRA_PKGS $FUZZ_PKGS" >&2
        exit 1
    fi
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq && apt-get install -y -qq --no-install-recommends \
        $BUILD_PKGS $PAPER_PKGS $EXTRA_PKGS $FUZZ_PKGS >/dev/null || exit 1
    echo "deps: installed $BUILD_PKGS $PAPER_PKGS $EXTRA_PKGS $FUZZ_PKGS"
    ;;
*) echo "usage: deps.sh check build|paper|fuzz|bench, or deps.sh install" >&2; exit 2 ;;
esac
