# Top-level build of the pantograph-catenary / NARX reproduction package.
#   make            library and tools (build/libpc.a, build/bin/pcsim)
#   make check      build and run every test; prints "N passed, M failed"
#   make paper      every experiment, every figure, and paper/report.pdf
#   make bench      benchmarks, one line "bench NAME VALUE UNIT" each
#   make check SAN=1  the same tests on an ASan + UBSan build (build-san/)
#   make fuzz       build the libFuzzer harnesses (clang) and run each for
#                   FUZZ_TIME seconds
#   make fig04 ...  one experiment (short names: fig04 .. fig11, table1, ...)
#   make calibrate  rerun the calibration search and the Elman start runs
#   make rounding   rerun Table 1 under several OpenBLAS core types
#   make dist       the archive to cite: source, report, results, checksums
#   make verify     rebuild and compare every result with an archive's list
#   make deps       install the Debian packages (as root) or name them
#   make clean      remove everything generated
# Quiet by default; V=1 shows the commands.

# Grouped targets (`A B &: ...`, one recipe making several files) need GNU
# make 4.3; an older make would read them as independent targets and run a
# recipe once per file, side by side under -j.
ifeq ($(filter grouped-target,$(.FEATURES)),)
$(error GNU make 4.3 or newer is needed (grouped targets); this is make $(MAKE_VERSION))
endif

.DELETE_ON_ERROR:
.SUFFIXES:
.SECONDARY:
.DEFAULT_GOAL := all

CC      ?= cc
CFLAGS  ?= -O2 -Wall -Wextra
# The flags the bit-identical results rest on (ISO C11, no FMA contraction,
# no fast-math), appended after any CFLAGS from the environment or the command
# line so that none can drop them.
override CFLAGS += -std=c11 -ffp-contract=off -fno-fast-math
# The library's areas, one folder each under src/ (one header per module,
# included by its bare name: every area is on the include path).
LIB_DIRS := base sim nn train sysid eval io
CPPFLAGS = $(LIB_DIRS:%=-Isrc/%) -Isrc/cli -MMD -MP
LDLIBS   = -lopenblas -lm

# SAN=1: the sanitizer build (AddressSanitizer with leak checking, and
# UndefinedBehaviorSanitizer, every report fatal) in build-san/; `make check
# SAN=1` runs every test with it and rebuilds with it the results that are
# missing or older than their sources (.SECONDARY below keeps a result that is
# newer than its sources even when a program that made it is missing, so
# .ci/run empties results/ first: every result is rebuilt by the sanitized
# programs and compared with the ordinary build's).
# Every report also goes to a file under build-san/sanitizer-reports/, which
# tests/run.sh turns into FAIL lines: a report from a program whose exit status
# a test does not look at (a leak found at exit) is a failure all the same.
SAN_REPORTS := $(CURDIR)/build-san/sanitizer-reports
ifeq ($(SAN),1)
override CFLAGS += -O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=all
override LDFLAGS += -fsanitize=address,undefined
export ASAN_OPTIONS := detect_leaks=1:abort_on_error=0:exitcode=86:log_path=$(SAN_REPORTS)/asan
export UBSAN_OPTIONS := print_stacktrace=1:halt_on_error=1:exitcode=87:log_path=$(SAN_REPORTS)/ubsan
export PC_SAN_REPORTS := $(SAN_REPORTS)
# The directory must exist before the first sanitized program runs; a new
# top-level make starts it empty.
$(shell $(if $(filter 0,$(MAKELEVEL)),rm -rf $(SAN_REPORTS);) mkdir -p $(SAN_REPORTS))
endif

# One BLAS thread: results bit-identical for a given seed and a given OpenBLAS
# core type (OpenBLAS picks its kernels by CPU: Haswell, SkylakeX, ...; their
# sums differ in the last bits), and make -j runs experiments side by side
# instead.
export OPENBLAS_NUM_THREADS := 1

# The version (one source: the file VERSION; CITATION.cff, the README's BibTeX
# entry, the report and every program's --version and provenance lines carry
# it, tests/test_version.sh checks that they agree) and the commit of this
# tree (tools/commit.sh: git's, or an archive's COMMIT file).
PC_VERSION := $(shell cat VERSION 2>/dev/null || echo unknown)
export PC_COMMIT := $(shell sh tools/commit.sh | tr -cd 'A-Za-z0-9._+-')
# The build stamp (src/base/pc_build.h): every link compiles
# src/base/pc_build.c with the version and the commit and links it ahead of
# libpc.a.  It is made inside
# the link recipe, never a prerequisite: a program is relinked only when its
# code changes, so a commit alone recomputes no result, and each program says
# the commit of the tree it was linked from.
stamp = $(CC) -Isrc/base $(CFLAGS) -DPC_BUILD_VERSION='"$(PC_VERSION)"' -DPC_BUILD_COMMIT='"$(PC_COMMIT)"' -c src/base/pc_build.c -o $@.build.o

ifeq ($(V),1)
Q :=
msg = @:
else
Q := @
msg = @printf '  %-5s %s\n' '$(1)' '$(2)'
endif

B := $(if $(filter 1,$(SAN)),build-san,build)
export B

# $(B)/flags.txt: the compiler and flags the objects of $(B) are built with.
# It is rewritten only when they change, and every object depends on it: `make
# CFLAGS=...` (or CC, CPPFLAGS, LDFLAGS, LDLIBS) rebuilds the library and so
# relinks every program, the same flags again rebuild nothing (SAN=1 builds in
# its own tree).  Compared when the Makefile is read and written by the rule,
# so that make -n shows the rebuild without writing the file.
FLAGS_TEXT := CC=$(CC) CPPFLAGS=$(CPPFLAGS) CFLAGS=$(CFLAGS) LDFLAGS=$(LDFLAGS) LDLIBS=$(LDLIBS)
FLAGS_STAMP := $(B)/flags.txt
flags_echo = printf '%s\n' '$(subst ','\'',$(FLAGS_TEXT))'
$(FLAGS_STAMP): $(shell $(flags_echo) | cmp -s - $(FLAGS_STAMP) || echo FORCE)
	$(Q)mkdir -p $(@D) && $(flags_echo) > $@

# $(call timed,EXPERIMENT) prefixes a command: its wall time goes to
# $(B)/timing/EXPERIMENT/TARGET.s; `make readmes` sums them into each
# experiment's README (the reference machine's time); `make bench` prints the
# two side by side (times are benchmarks, never tests).
timed = sh tools/timed.sh $(B)/timing/$(1)/$(notdir $@).s

# The canonical seed: the single run of Table 1 and the data set of Figure 4.
# SEEDS: the independent seeds of the spread (irregularity draw, force noise and
# weight initialisation all change with the seed); CANONICAL_SEED is among them.
CANONICAL_SEED := 1
SEEDS := $(shell seq 1 20)

# ---- library and tools -------------------------------------------------------
# libpc.a: the numerical library (never prints, never exits), src/AREA/ for
# each area of LIB_DIRS.  libpccli.a: src/cli/, the command-line helpers the
# tools and experiments share.
LIB_SRC  := $(foreach d,$(LIB_DIRS),$(wildcard src/$(d)/*.c))
LIB_OBJ  := $(LIB_SRC:src/%.c=$(B)/obj/%.o)
LIB      := $(B)/libpc.a
CLI_SRC  := $(wildcard src/cli/*.c)
CLI_OBJ  := $(CLI_SRC:src/cli/%.c=$(B)/obj/cli/%.o)
CLILIB   := $(B)/libpccli.a
TOOL_SRC := $(wildcard src/tools/*.c)
TOOLS    := $(TOOL_SRC:src/tools/%.c=$(B)/bin/%)
PCSIM    := $(B)/bin/pcsim
PCFIT    := $(B)/bin/pcfit

all: $(LIB) $(CLILIB) $(TOOLS)

$(B)/deps-build.ok: tools/deps.sh
	$(call msg,DEPS,build tools)
	$(Q)sh tools/deps.sh check build
	$(Q)mkdir -p $(@D) && touch $@

$(LIB_OBJ): $(B)/obj/%.o: src/%.c $(FLAGS_STAMP) | $(B)/deps-build.ok
	$(call msg,CC,$<)
	$(Q)mkdir -p $(@D)
	$(Q)$(CC) $(CPPFLAGS) $(CFLAGS) -c $< -o $@

$(CLI_OBJ): $(B)/obj/cli/%.o: src/cli/%.c $(FLAGS_STAMP) | $(B)/deps-build.ok
	$(call msg,CC,$<)
	$(Q)mkdir -p $(@D)
	$(Q)$(CC) $(CPPFLAGS) $(CFLAGS) -c $< -o $@

# The eqs. (9)-(12) loop is the package's hot spot; -O3 lets gcc vectorise it
# (IEEE semantics unchanged: no fast-math, no FMA contraction), see pc_sgdreg.c.
$(B)/obj/train/pc_sgdreg.o: override CFLAGS += -O3
# The lagged-product pass of the FIR statistics (pc_fir.c) likewise, vectorised
# across the lags.
$(B)/obj/sysid/pc_fir.o: override CFLAGS += -O3

# The OpenBLAS version and core type this environment runs with (OpenBLAS's
# choice for the CPU, or the one OPENBLAS_CORETYPE names), rewritten only when
# it changes.  libpc.a depends on it, so that a change of kernels relinks every
# program and recomputes every result: results are bit-identical only for the
# same OpenBLAS version and core type, and make never mixes two in results/.
# VERSION too: a new version relinks every program (a release's results say
# its version), where a new commit alone relinks none (the stamp above).
$(B)/blascore: tools/blascore.c | $(B)/deps-build.ok
	$(Q)mkdir -p $(@D) && $(CC) -O2 $< -lopenblas -o $@.tmp && mv $@.tmp $@
$(B)/openblas-core.txt: $(B)/blascore FORCE
	$(Q)$(B)/blascore > $@.tmp && { cmp -s $@.tmp $@ && rm -f $@.tmp || { $(if $(wildcard $@),printf '  %-5s %s\n' BLAS "kernels changed to $$(sed 's/.*; //' $@.tmp): every result is remade" &&) mv $@.tmp $@; }; }

$(LIB): $(LIB_OBJ) $(B)/openblas-core.txt VERSION
	$(call msg,AR,$@)
	$(Q)rm -f $@.tmp && ar rcs $@.tmp $(LIB_OBJ) && mv $@.tmp $@

$(CLILIB): $(CLI_OBJ)
	$(call msg,AR,$@)
	$(Q)rm -f $@.tmp && ar rcs $@.tmp $^ && mv $@.tmp $@

$(TOOLS): $(B)/bin/%: src/tools/%.c $(CLILIB) $(LIB)
	$(call msg,LINK,$@)
	$(Q)mkdir -p $(@D) $(B)/obj/tools
	$(Q)$(stamp) && $(CC) $(CPPFLAGS) -MF $(B)/obj/tools/$*.d -MT $@ $(CFLAGS) $(LDFLAGS) $< $@.build.o $(CLILIB) $(LIB) $(LDLIBS) -o $@.tmp && mv $@.tmp $@

# ---- tests ---------------------------------------------------------------------
TEST_SRC  := $(wildcard tests/test_*.c)
TEST_BINS := $(TEST_SRC:tests/%.c=$(B)/tests/%)

# Failure injection: tests/oom/shim.c, linked with --wrap so that every
# allocation of the package's own code can be made to fail (tests/oom/shim.h);
# the library test, and the tools for tests/test_oom_tools.sh.
OOM_WRAP := -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc,--wrap=free,--wrap=strdup,--wrap=getline
OOM_TOOLS := $(TOOL_SRC:src/tools/%.c=$(B)/oom/%)
$(B)/oom/shim.o: tests/oom/shim.c tests/oom/shim.h $(FLAGS_STAMP) | $(B)/deps-build.ok
	$(call msg,CC,$<)
	$(Q)mkdir -p $(@D)
	$(Q)$(CC) $(CPPFLAGS) $(CFLAGS) -c $< -o $@
$(B)/oom/test_oom: tests/oom/test_oom.c tests/oom/shim.h tests/pc_test.h $(B)/oom/shim.o $(LIB)
	$(call msg,LINK,$@)
	$(Q)$(stamp) && $(CC) $(CPPFLAGS) -Itests -Itests/oom -MF $@.d -MT $@ $(CFLAGS) $(LDFLAGS) $< $@.build.o $(B)/oom/shim.o $(LIB) $(LDLIBS) $(OOM_WRAP) -o $@.tmp && mv $@.tmp $@
$(OOM_TOOLS): $(B)/oom/%: src/tools/%.c $(B)/oom/shim.o $(CLILIB) $(LIB)
	$(call msg,LINK,$@)
	$(Q)$(stamp) && $(CC) $(CPPFLAGS) -MF $@.d -MT $@ $(CFLAGS) $(LDFLAGS) $< $@.build.o $(B)/oom/shim.o $(CLILIB) $(LIB) $(LDLIBS) $(OOM_WRAP) -o $@.tmp && mv $@.tmp $@
TEST_BINS += $(B)/oom/test_oom

# Fuzz harnesses (tests/fuzz/fuzz_NAME.c, corpus tests/fuzz/NAME/): in the
# ordinary build each is linked with tests/fuzz/replay.c instead of libFuzzer,
# and tests/test_fuzz_replay.sh feeds it every file of its corpus.
FUZZ_SRC    := $(wildcard tests/fuzz/fuzz_*.c)
FUZZ_NAMES  := $(FUZZ_SRC:tests/fuzz/fuzz_%.c=%)
REPLAY_BINS := $(FUZZ_NAMES:%=$(B)/fuzz/replay-%)
$(REPLAY_BINS): $(B)/fuzz/replay-%: tests/fuzz/fuzz_%.c tests/fuzz/replay.c tests/fuzz/fuzz.h $(LIB)
	$(call msg,LINK,$@)
	$(Q)mkdir -p $(@D)
	$(Q)$(stamp) && $(CC) $(CPPFLAGS) -Itests/fuzz -MF $@.d -MT $@ $(CFLAGS) $(LDFLAGS) $< tests/fuzz/replay.c $@.build.o $(LIB) $(LDLIBS) -o $@.tmp && mv $@.tmp $@

$(TEST_SRC:tests/%.c=$(B)/tests/%): $(B)/tests/%: tests/%.c tests/pc_test.h $(LIB)
	$(call msg,LINK,$@)
	$(Q)mkdir -p $(@D)
	$(Q)$(stamp) && $(CC) $(CPPFLAGS) -Itests -MF $@.d -MT $@ $(CFLAGS) $(LDFLAGS) $< $@.build.o $(LIB) $(LDLIBS) -o $@.tmp && mv $@.tmp $@

# Tests of the results (Table 1 tolerances, report macros) need the results;
# CHECK_DEPS collects what rules.mk files add.
CHECK_DEPS :=

# ---- benchmarks ----------------------------------------------------------------
# bench_fann needs FANN (libfann-dev): `make bench` sets it up as make paper
# and make check set up theirs (tools/deps.sh check bench installs it as root),
# and builds it only then; otherwise it prints "bench ... skipped: REASON".
BENCH_SRC  := $(filter-out bench/bench_fann.c,$(wildcard bench/bench_*.c))
BENCH_BINS := $(BENCH_SRC:bench/%.c=$(B)/bench/%)

$(B)/bench/bench_fann: bench/bench_fann.c $(LIB)
	$(call msg,LINK,$@)
	$(Q)mkdir -p $(@D)
	$(Q)$(stamp) && $(CC) $(CPPFLAGS) -MF $@.d -MT $@ $(CFLAGS) $(LDFLAGS) $< $@.build.o $(LIB) -ldoublefann $(LDLIBS) -o $@.tmp && mv $@.tmp $@

$(BENCH_SRC:bench/%.c=$(B)/bench/%): $(B)/bench/%: bench/%.c $(LIB)
	$(call msg,LINK,$@)
	$(Q)mkdir -p $(@D)
	$(Q)$(stamp) && $(CC) $(CPPFLAGS) -MF $@.d -MT $@ $(CFLAGS) $(LDFLAGS) $< $@.build.o $(LIB) $(LDLIBS) -o $@.tmp && mv $@.tmp $@

# BENCH_SCRIPTS: shell benchmarks that rules.mk files add (wall-clock of whole
# pipelines); each prints its own "bench" lines.
BENCH_SCRIPTS := bench/bench_pipeline.sh
# pcfit on the measured-data test system (tests/sysid-system.awk).
BENCH_SCRIPTS += bench/bench_pcfit.sh
# The cost of pinning OpenBLAS's generic kernels (the Prescott reference mode).
BENCH_SCRIPTS += bench/bench_kernels.sh

# ---- experiments ---------------------------------------------------------------
# Every experiments/NAME/ holds NAME.c (writes results/), NAME.gp (draws
# figures/NAME.{tex,pdf} with cairolatex) when it has a figure, and rules.mk,
# which names the program's inputs and outputs.  The program itself is built
# by the generic rule below.
EXPS := $(notdir $(wildcard experiments/*))
define exp_prog
$(B)/exp/$(1): experiments/$(1)/$(1).c $(CLILIB) $(LIB)
	$$(call msg,LINK,$$@)
	$$(Q)mkdir -p $$(@D)
	$$(Q)$$(stamp) && $$(CC) $$(CPPFLAGS) -MF $$@.d -MT $$@ $$(CFLAGS) $$(LDFLAGS) $$< $$@.build.o $$(CLILIB) $$(LIB) $$(LDLIBS) -o $$@.tmp && mv $$@.tmp $$@
endef
$(foreach e,$(EXPS),$(if $(wildcard experiments/$(e)/$(e).c),$(eval $(call exp_prog,$(e)))))

# Draw figures/FIG.tex + figures/FIG.pdf from experiments/NAME/FIG.gp ($(1) = NAME,
# $(2) = FIG: NAME itself, or NAME-calibrated for its calibrated companion), in a
# scratch directory so that the two outputs appear together or not at all and
# the .tex refers to the pdf by its bare name (the report's graphicspath).
# Cairo stamps the PDF with the wall-clock time; the stamp is replaced by a
# fixed one of the same length, so a figure is byte-identical from run to run.
define exp_fig
figures/$(2).tex figures/$(2).pdf &: experiments/$(1)/$(2).gp figures/style.gp $$($(2)_DATA) | $(B)/deps-paper.ok
	$$(call msg,PLOT,$(2))
	$$(Q)rm -rf $(B)/gp/$(2) && mkdir -p $(B)/gp/$(2) figures
	$$(Q)cd $(B)/gp/$(2) && TOP=$$(CURDIR) gnuplot -e "top='$$(CURDIR)'; canon='$(CANONICAL_SEED)'; seeds='$(strip $(SEEDS))'" $$(CURDIR)/experiments/$(1)/$(2).gp
	$$(Q)perl -pi -e 's{/CreationDate \(D:\d{14}Z\)}{/CreationDate (D:19700101000000Z)}' $(B)/gp/$(2)/$(2).pdf
	$$(Q)mv $(B)/gp/$(2)/$(2).pdf figures/$(2).pdf && mv $(B)/gp/$(2)/$(2).tex figures/$(2).tex

# The same figure alone, its labels typeset by LaTeX as in the report, on a
# page cut to the figure (figures/standalone.tex; pdflatex sets the page size).
figures/$(2)-standalone.pdf: figures/$(2).tex figures/$(2).pdf figures/standalone.tex | $(B)/deps-paper.ok
	$$(call msg,TEX,$$@)
	$$(Q)rm -rf $(B)/standalone/$(2) && mkdir -p $(B)/standalone/$(2)
	$$(Q)cp figures/$(2).tex figures/$(2).pdf $(B)/standalone/$(2)/ && \
	  sed 's/FIGURE/$(2)/' figures/standalone.tex > $(B)/standalone/$(2)/standalone.tex && \
	  cd $(B)/standalone/$(2) && SOURCE_DATE_EPOCH=0 pdflatex -interaction=nonstopmode -halt-on-error standalone.tex > log.txt 2>&1 || { tail -n 20 log.txt; exit 1; }
	$$(Q)cp $(B)/standalone/$(2)/standalone.pdf $$@.tmp && mv $$@.tmp $$@
endef

FIGURES :=
STANDALONE :=
MACROS  :=
TABLES  :=
comma := ,
empty :=
space := $(empty) $(empty)
# The files experiments hand to each other: one experiment's rules.mk makes
# them, others read them.  Every name that more than one rules.mk uses is
# defined here, before any rules.mk is read, and nowhere else: make expands a
# rule's targets and prerequisites when it reads them, so a name defined in
# another rules.mk would depend on the order they are read in.
FIG04_REC  := results/fig04-simulated-data.tsv
RECORDS    := $(SEEDS:%=results/records/seed-%.tsv)
TAB1_PAPER := experiments/table1-model-comparison/paper-table1.tsv
SEL_CHOSEN := results/select-hyperparameters-chosen.txt
# Per-seed model runs (fig05, fig06, fig07 and the Table 1 extra rows).
BP_DIR     := results/models/bp
BP_METRICS := $(SEEDS:%=$(BP_DIR)/seed-%-metrics.tsv)
ELMAN_DIR  := results/models/elman
ELMAN_METRICS := $(SEEDS:%=$(ELMAN_DIR)/static-seed-%-metrics.tsv)
NARX_DIR   := results/models/narx-r
NARX_METRICS := $(SEEDS:%=$(NARX_DIR)/seed-%-metrics.tsv) $(SEEDS:%=$(NARX_DIR)/seed-%-freerun-metrics.tsv)
ARX_DIR    := results/models/linear-arx
ARX_METRICS := $(SEEDS:%=$(ARX_DIR)/seed-%-metrics.tsv)
ABL_DIR    := results/models/narx-r-independent-u
ABL_METRICS := $(SEEDS:%=$(ABL_DIR)/seed-%-metrics.tsv)
HARM_DIR   := results/models/harmonic-time
HARM_METRICS := $(SEEDS:%=$(HARM_DIR)/seed-%-metrics.tsv)
# Elman-LM from several starts (experiments/elman-starts): the runs of make
# calibrate, their committed copy, and make paper's per-seed files.
ES_W       := results/elman-starts
ES_RUNS    := experiments/elman-starts/runs.tsv
ES_DIR     := results/models/elman-starts
# The start whose runs are Table 1's and the spread figure's Elman oscillator rows.
ES_TABLE_START := oscillator-ls-exact
# The calibrated column (experiments/calibrate-to-paper): the committed
# choice, the seeds its search looked at, make paper's confirmation runs.
CAL_CHOSEN := experiments/calibrate-to-paper/chosen.tsv
CAL_SEEDS  := 1 2 3 4 5
CAL_RUN    := results/calibrated
CAL_METRICS := $(foreach m,BP Elman-LM NARX-R,$(SEEDS:%=$(CAL_RUN)/$(m)/seed-%-metrics.tsv))

# The experiment index's lists of inputs and outputs (NAME_IN, NAME_OUT) come
# from the rules: in a rule, $(call exp_out,NAME,FILES) and $(call
# exp_in,NAME,FILES) stand for FILES and add them to NAME's list (a pattern's
# % shown as N, a seed); an experiment with NAME.gp gets its figure and
# standalone page added after every rules.mk is read.  A rules.mk adds by hand
# (NAME_IN += ...) only what no rule of it names: the library sources a
# program rests on, or one file of a family its rules make or read.
exp_out = $(eval $(1)_OUT += $(subst %,N,$(2)))$(2)
exp_in = $(eval $(1)_IN += $(subst %,N,$(2)))$(2)

# $(call canonical_figure,NAME,SHORT,EXT,RUN,CALMODEL): Figures 8-11, each
# drawn from a training experiment's outputs file of the canonical seed,
# without retraining: NAME's program reads RUNseed-$(CANONICAL_SEED)-outputs.tsv
# and writes results/NAME.EXT (what NAME.gp draws) and NAME's macros; its
# companion in the CALIBRATED reading reads the canonical seed's calibrated run
# of CALMODEL (experiments/calibrate-to-paper; Table 1's calibrated column) and
# writes results/NAME-calibrated.EXT (what NAME-calibrated.gp draws) and its
# macros.  `make SHORT` makes both figures, `make SHORT-calibrated` the second.
define canonical_figure
$(call exp_out,$(1),results/$(1).$(3) results/macros/$(1).tex) &: $(B)/exp/$(1) $(4)seed-$(CANONICAL_SEED)-outputs.tsv
	$$(call msg,RUN,$(1))
	$$(Q)mkdir -p results/macros
	$$(Q)$$(call timed,$(1)) $(B)/exp/$(1) $(4)seed-$(CANONICAL_SEED)-outputs.tsv results/$(1).$(3) results/macros/$(1).tex
$(1)_DATA := results/$(1).$(3) $(4)seed-$(CANONICAL_SEED)-outputs.tsv
$(1)_IN += $(subst %,N,$(4)seed-%-outputs.tsv) $(CAL_RUN)/$(5)/seed-N-outputs.tsv
MACROS += results/macros/$(1).tex
$(call exp_out,$(1),results/$(1)-calibrated.$(3) results/macros/$(1)-calibrated.tex) &: $(B)/exp/$(1) $(CAL_RUN)/$(5)/seed-$(CANONICAL_SEED)-outputs.tsv
	$$(call msg,RUN,$(1) calibrated)
	$$(Q)mkdir -p results/macros
	$$(Q)$$(call timed,$(1)) $(B)/exp/$(1) --calibrated $(CAL_RUN)/$(5)/seed-$(CANONICAL_SEED)-outputs.tsv results/$(1)-calibrated.$(3) results/macros/$(1)-calibrated.tex
$(1)-calibrated_DATA := results/$(1)-calibrated.$(3) $(CAL_RUN)/$(5)/seed-$(CANONICAL_SEED)-outputs.tsv
MACROS += results/macros/$(1)-calibrated.tex
$(2): figures/$(1).pdf figures/$(1)-standalone.pdf $(2)-calibrated
$(2)-calibrated: figures/$(1)-calibrated.pdf figures/$(1)-calibrated-standalone.pdf
.PHONY: $(2) $(2)-calibrated
endef

# RULES_ORDER=reverse reads the rules.mk files in reverse name order (for
# tests/test_make.sh, which checks that the order changes no rule, no
# prerequisite and no command).
RULES_MK := $(sort $(wildcard experiments/*/rules.mk))
ifeq ($(RULES_ORDER),reverse)
RULES_MK := $(shell printf '%s\n' $(RULES_MK) | sort -r)
endif
include $(RULES_MK)
$(foreach e,$(EXPS),$(if $(wildcard experiments/$(e)/$(e).gp),$(eval $(call exp_fig,$(e),$(e)))$(eval FIGURES += figures/$(e).tex)$(eval STANDALONE += figures/$(e)-standalone.pdf)$(eval $(e)_OUT += $(filter-out $($(e)_OUT),figures/$(e).pdf figures/$(e)-standalone.pdf))))
# A figure's companion in the calibrated reading (experiments/NAME/NAME-calibrated.gp):
# figures/NAME-calibrated.{tex,pdf} and its standalone page, drawn the same way.
$(foreach e,$(EXPS),$(if $(wildcard experiments/$(e)/$(e)-calibrated.gp),$(eval $(call exp_fig,$(e),$(e)-calibrated))$(eval FIGURES += figures/$(e)-calibrated.tex)$(eval STANDALONE += figures/$(e)-calibrated-standalone.pdf)$(eval $(e)_OUT += $(filter-out $($(e)_OUT),figures/$(e)-calibrated.pdf figures/$(e)-calibrated-standalone.pdf))))

results:
	$(Q)mkdir -p results

# ---- experiment index ------------------------------------------------------------
# One row per experiment from its rules.mk (NAME_ITEM, NAME_TARGET, and
# NAME_IN, NAME_OUT from its rules, exp_in and exp_out above), rewritten only when it changes; tools/expindex.sh turns it into
# `make list`, the generated part of every README.md (`make readmes`, with the
# times of the last build) and the report's appendix.
EXP_INDEX := results/experiments.tsv
$(EXP_INDEX): FORCE
	$(Q)mkdir -p $(@D)
	$(Q){ :; $(foreach e,$(EXPS),printf '%s\t%s\t%s\t%s\t%s\n' '$(e)' '$($(e)_ITEM)' '$($(e)_TARGET)' '$(strip $($(e)_IN))' '$(strip $($(e)_OUT))';) } > $@.tmp && \
	  { cmp -s $@.tmp $@ && rm -f $@.tmp || mv $@.tmp $@; }
results/macros/experiment-index.tex: $(EXP_INDEX) tools/expindex.sh $(wildcard experiments/*/README.md)
	$(call msg,GEN,$@)
	$(Q)mkdir -p $(@D)
	$(Q)sh tools/expindex.sh tex $(EXP_INDEX) $@
TABLES += results/macros/experiment-index.tex
list: $(EXP_INDEX)
	$(Q)sh tools/expindex.sh list $(EXP_INDEX)
# The top-level README's generated part (status table, findings) comes from
# tools/readme-findings.md.in and the report's macros.
readmes: $(EXP_INDEX) paper/report.pdf
	$(Q)sh tools/expindex.sh readmes $(EXP_INDEX) $(B)/timing
	$(Q)sh tools/readme-findings.sh readme tools/readme-findings.md.in README.md
.PHONY: list readmes

# ---- fuzzing --------------------------------------------------------------------
# make fuzz: the library and the harnesses built by clang with libFuzzer, ASan
# and UBSan in build-fuzz/; each harness runs FUZZ_TIME seconds from its seed
# corpus tests/fuzz/NAME/ (new inputs go to build-fuzz/corpus/NAME/, never to
# the repository).  A crash stops the run and leaves its input in
# build-fuzz/crashes/; fix the bug and copy the input into tests/fuzz/NAME/,
# where make check replays it from then on.
FUZZ_TIME ?= 10
FUZZ_B    := build-fuzz
FUZZ_CC   := clang
FUZZ_CFLAGS := -O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined \
	-fno-sanitize-recover=all -std=c11 -ffp-contract=off -fno-fast-math -Wall -Wextra
FUZZ_OBJ  := $(LIB_SRC:src/%.c=$(FUZZ_B)/obj/%.o)
FUZZ_BINS := $(FUZZ_NAMES:%=$(FUZZ_B)/fuzz-%)

$(FUZZ_B)/deps-fuzz.ok: tools/deps.sh
	$(call msg,DEPS,fuzz tools)
	$(Q)sh tools/deps.sh check fuzz
	$(Q)mkdir -p $(@D) && touch $@

$(FUZZ_OBJ): $(FUZZ_B)/obj/%.o: src/%.c | $(FUZZ_B)/deps-fuzz.ok
	$(call msg,CC,$< (fuzz))
	$(Q)mkdir -p $(@D)
	$(Q)$(FUZZ_CC) $(CPPFLAGS) $(FUZZ_CFLAGS) -fsanitize=fuzzer-no-link -c $< -o $@

$(FUZZ_B)/libpc.a: $(FUZZ_OBJ)
	$(call msg,AR,$@)
	$(Q)rm -f $@.tmp && ar rcs $@.tmp $^ && mv $@.tmp $@

$(FUZZ_BINS): $(FUZZ_B)/fuzz-%: tests/fuzz/fuzz_%.c tests/fuzz/fuzz.h $(FUZZ_B)/libpc.a
	$(call msg,LINK,$@)
	$(Q)$(FUZZ_CC) $(CPPFLAGS) -Itests/fuzz -MF $@.d -MT $@ $(FUZZ_CFLAGS) -fsanitize=fuzzer $< $(FUZZ_B)/libpc.a $(LDLIBS) -o $@.tmp && mv $@.tmp $@

fuzz: $(FUZZ_BINS)
	$(Q)mkdir -p $(FUZZ_B)/crashes
	$(Q)for n in $(FUZZ_NAMES); do \
	  mkdir -p $(FUZZ_B)/corpus/$$n; \
	  log=$(FUZZ_B)/fuzz-$$n.log; \
	  if ! ASAN_OPTIONS=detect_leaks=1 $(FUZZ_B)/fuzz-$$n -max_total_time=$(FUZZ_TIME) -timeout=10 \
	      -rss_limit_mb=1024 -print_final_stats=1 -artifact_prefix=$(FUZZ_B)/crashes/$$n- \
	      $(FUZZ_B)/corpus/$$n tests/fuzz/$$n > $$log 2>&1; then \
	    tail -n 30 $$log; \
	    echo "fuzz: $$n failed; its input is in $(FUZZ_B)/crashes/ (fix, then copy it into tests/fuzz/$$n/)"; \
	    exit 1; \
	  fi; \
	  runs=$$(sed -n 's/^stat::number_of_executed_units: *//p' $$log); \
	  printf '  FUZZ  %-7s %s s, %s runs, corpus %s inputs, no crash\n' $$n $(FUZZ_TIME) "$$runs" \
	    "$$(find $(FUZZ_B)/corpus/$$n tests/fuzz/$$n -type f | wc -l)"; \
	done

# ---- report --------------------------------------------------------------------
$(B)/deps-paper.ok: tools/deps.sh
	$(call msg,DEPS,report tools)
	$(Q)sh tools/deps.sh check paper
	$(Q)mkdir -p $(@D) && touch $@

PAPER_SRC := $(wildcard paper/*.tex paper/*.bib paper/diagrams/*.tex)

# Provenance of the build: version, commit, compiler, libraries, OpenBLAS's
# core type, CPU (regenerated when the commit changes, so the report never
# shows a stale one, and with pcsim, which is relinked when the kernels change).
$(B)/provenance.commit: FORCE
	$(Q)mkdir -p $(@D)
	$(Q)echo '$(PC_COMMIT)' | cmp -s - $@ || echo '$(PC_COMMIT)' > $@
results/macros/provenance.tex: tools/provenance.sh $(B)/provenance.commit VERSION $(PCSIM) | $(B)/deps-paper.ok
	$(call msg,GEN,$@)
	$(Q)mkdir -p $(@D)
	$(Q)sh tools/provenance.sh $(PCSIM) > $@.tmp && mv $@.tmp $@
MACROS += results/macros/provenance.tex

# all.tex inputs every experiment's macro file, so the report needs one line.
# It is rewritten only when the list changes (FORCE + cmp), so it never holds a
# stale list and never triggers a needless rebuild of the report.
results/macros/all.tex: FORCE | $(MACROS)
	$(Q)mkdir -p $(@D)
	$(Q)for f in $(sort $(MACROS)); do echo "\\input{../$$f}"; done > $@.tmp && \
	  { cmp -s $@.tmp $@ && rm -f $@.tmp || mv $@.tmp $@; }

paper/report.pdf: $(PAPER_SRC) $(FIGURES) $(MACROS) $(TABLES) results/macros/all.tex | $(B)/deps-paper.ok
	$(call msg,TEX,$@)
	$(Q)mkdir -p $(B)/paper
	$(Q)cd paper && latexmk -pdf -halt-on-error -interaction=nonstopmode -outdir=../$(B)/paper report.tex > ../$(B)/paper/latexmk.log 2>&1 || { tail -n 40 ../$(B)/paper/latexmk.log; grep -A3 '^!' ../$(B)/paper/report.log | head -20; exit 1; }
	$(Q)cp $(B)/paper/report.pdf $@.tmp && mv $@.tmp $@

paper: paper/report.pdf $(STANDALONE)

# ---- dist and verify -----------------------------------------------------------
# make dist: build/dist/pantograph-narx-VERSION-COMMIT.tar.gz, the committed
# source with the built report, every result file and their checksum list
# (tools/dist.sh; a tree with uncommitted changes is refused).  make verify:
# rebuild (make paper) and compare every result with an archive's list under
# the reproducibility contract (tools/verify.sh): in an unpacked archive with
# its own dist/, in a clone with DIST=ARCHIVE.tar.gz (default: the newest in
# build/dist/).  For a rebuild from nothing in a clone: make clean && make verify.
dist: paper
	$(Q)sh tools/dist.sh --out build/dist
verify: paper
	$(Q)if [ -f dist/results.sha256 ]; then sh tools/verify.sh dist; else \
	  a='$(DIST)'; [ -n "$$a" ] || a=$$(ls -t build/dist/*.tar.gz 2>/dev/null | head -n 1); \
	  if [ -z "$$a" ]; then echo "make verify: no archive: make dist first, or give DIST=ARCHIVE.tar.gz"; exit 1; fi; \
	  sh tools/verify.sh "$$a"; fi
.PHONY: dist verify

# ---- check, bench, clean --------------------------------------------------------
# make check builds everything its tests look at: the report and every
# standalone figure the experiments' READMEs list (make check from a clean
# clone, without make paper first, is green; .ci/run runs both orders).
CHECK_DEPS += paper/report.pdf $(STANDALONE)
check: $(TEST_BINS) $(TOOLS) $(OOM_TOOLS) $(REPLAY_BINS) $(CHECK_DEPS)
	$(Q)sh tests/run.sh $(TEST_BINS)

# FANN is looked for (and, as root on Debian, installed) when make bench runs,
# not when the Makefile is read, so that an install in this run is used.
bench: $(BENCH_BINS) $(TOOLS)
	$(Q)for b in $(BENCH_BINS); do ./$$b || exit 1; done
	$(Q)if why=$$(sh tools/deps.sh check bench 2>&1); then \
	  [ -z "$$why" ] || printf '%s\n' "$$why" >&2; \
	  $(MAKE) --no-print-directory $(B)/bench/bench_fann && ./$(B)/bench/bench_fann || exit 1; \
	else \
	  echo "bench narx_sgd_speedup_vs_fann skipped: $$(printf '%s\n' "$$why" | tail -n 1 | sed 's/^deps: //')"; \
	fi
	$(Q)for s in $(BENCH_SCRIPTS); do sh $$s || exit 1; done

deps:
	$(Q)sh tools/deps.sh install

clean:
	rm -rf build build-san build-fuzz results/* figures/fig*.pdf figures/fig*.tex paper/report.pdf \
	  $(filter-out figures/style.gp figures/standalone.tex,$(wildcard figures/*))

FORCE:
.PHONY: all check bench paper deps clean fuzz FORCE

-include $(shell find $(B) $(FUZZ_B) -name '*.d' 2>/dev/null)
