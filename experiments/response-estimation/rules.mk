# Beyond the paper: the response estimators (src/sysid/pc_sysid.h) against the
# simulator's ground truth on a grid of record length x force noise x
# irregularity amplitude, and on a second pantograph and catenary
# (other.par).  One make job per slice of the grid, so that -j2 runs them
# side by side; the summary checks the targets of targets.tsv.
RE := response-estimation
RE_DIR := results/$(RE)
RE_OTHER := experiments/$(RE)/other.par
# JOB = CONFIG LEN_S SEED_FIRST SEED_LAST CELLS
RE_JOB_paper-20a := paper 20 1 25 all
RE_JOB_paper-20b := paper 20 26 100 0.05:0.5
RE_JOB_paper-100 := paper 100 1 25 all
RE_JOB_paper-600a := paper 600 1 12 all
RE_JOB_paper-600b := paper 600 13 25 all
RE_JOB_other-20 := $(RE_OTHER) 20 1 25 0.05:0.5,0.05:10,0:0.5
RE_JOB_other-100 := $(RE_OTHER) 100 1 25 0.05:0.5,0:0.5
RE_JOB_other-600 := $(RE_OTHER) 600 1 25 0.05:0.5,0.01:0.5
RE_JOBS := paper-20a paper-20b paper-100 paper-600a paper-600b other-20 other-100 other-600
RE_RUNS := $(call exp_out,$(RE),$(RE_JOBS:%=$(RE_DIR)/runs-%.tsv))
$(RE_DIR)/runs-%.tsv: $(B)/exp/$(RE) $(RE_OTHER) experiments/$(RE)/rules.mk
	$(call msg,RUN,$(RE) $*)
	$(Q)mkdir -p $(RE_DIR)
	$(Q)$(call timed,$(RE)) $(B)/exp/$(RE) grid $(RE_JOB_$*) $@
$(call exp_out,$(RE),results/$(RE).tsv results/$(RE)-targets.tsv results/$(RE)-figure.tsv results/$(RE)-table.tex results/macros/$(RE).tex) &: $(B)/exp/$(RE) $(call exp_in,$(RE),experiments/$(RE)/targets.tsv $(RE_OTHER)) $(RE_RUNS)
	$(call msg,RUN,$(RE) summary)
	$(Q)mkdir -p results/macros
	$(Q)$(call timed,$(RE)) $(B)/exp/$(RE) summary experiments/$(RE)/targets.tsv $(RE_OTHER) results/$(RE).tsv results/$(RE)-targets.tsv results/macros/$(RE).tex results/$(RE)-figure.tsv results/$(RE)-table.tex $(RE_RUNS)
$(RE)_DATA := results/$(RE)-figure.tsv
MACROS += results/macros/$(RE).tex
TABLES += results/$(RE)-table.tex
CHECK_DEPS += results/$(RE)-targets.tsv $(B)/exp/$(RE)
estimation: figures/$(RE).pdf figures/$(RE)-standalone.pdf results/macros/$(RE).tex results/$(RE)-table.tex
.PHONY: estimation
BENCH_SCRIPTS += bench/bench_response_estimation.sh

# Experiment index (README.md, make list, the report's appendix).
response-estimation_ITEM := beyond the paper (estimating the response from one record)
response-estimation_TARGET := estimation
