#!/bin/sh
# deps.sh -- find (and, as root on Debian, install) what the package needs.
#   deps.sh check build   compiler + OpenBLAS headers and library
#   deps.sh check paper   gnuplot with cairolatex, pdflatex, latexmk, TikZ
#   deps.sh install       apt-get update + install everything (root only)
# A failed check prints one line naming the Debian packages to install.
set -u
BUILD_PKGS="gcc make libopenblas-dev"
PAPER_PKGS="gnuplot-nox texlive-latex-base texlive-latex-recommended texlive-pictures texlive-fonts-recommended latexmk"
EXTRA_PKGS="libfann-dev poppler-utils"
CC=${CC:-cc}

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
        echo "deps: missing$missing; install the Debian packages: $PAPER_PKGS (as root: make deps)" >&2
        exit 1
    fi
}

case "${1:-}/${2:-}" in
check/build) check_build ;;
check/paper) check_paper ;;
install/*)
    if [ "$(id -u)" != 0 ] || ! command -v apt-get >/dev/null 2>&1; then
        echo "deps: run as root on Debian, or install: $BUILD_PKGS $PAPER_PKGS $EXTRA_PKGS" >&2
        exit 1
    fi
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq && apt-get install -y -qq --no-install-recommends \
        $BUILD_PKGS $PAPER_PKGS $EXTRA_PKGS >/dev/null || exit 1
    echo "deps: installed $BUILD_PKGS $PAPER_PKGS $EXTRA_PKGS"
    ;;
*) echo "usage: deps.sh check build|paper, or deps.sh install" >&2; exit 2 ;;
esac
