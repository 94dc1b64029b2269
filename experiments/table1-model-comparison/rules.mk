# Table 1: every model's metrics over all seeds against the paper's values.
TAB1 := table1-model-comparison
TAB1_PAPER := experiments/$(TAB1)/paper-table1.tsv
comma := ,
empty :=
space := $(empty) $(empty)
results/$(TAB1).tsv results/macros/$(TAB1).tex results/macros/$(TAB1)-rows.tex &: $(B)/exp/$(TAB1) $(TAB1_PAPER) $(BP_METRICS) $(ELMAN_METRICS) $(NARX_METRICS) $(ELMAN_EXACT_METRICS) $(ARX_METRICS) $(ABL_METRICS)
	$(call msg,RUN,$(TAB1))
	$(Q)mkdir -p results/macros
	$(Q)$(B)/exp/$(TAB1) $(TAB1_PAPER) results/$(TAB1).tsv results/macros/$(TAB1).tex results/macros/$(TAB1)-rows.tex \
	  $(CANONICAL_SEED) $(subst $(space),$(comma),$(strip $(SEEDS))) \
	  BP=$(BP_DIR)/seed-@-metrics.tsv Elman-LM=$(ELMAN_DIR)/static-seed-@-metrics.tsv \
	  NARX-R=$(NARX_DIR)/seed-@-metrics.tsv Elman-LM-exact=$(ELMAN_DIR)/exact-seed-@-metrics.tsv \
	  NARX-R-freerun=$(NARX_DIR)/seed-@-freerun-metrics.tsv \
	  ARX-linear=$(ARX_DIR)/seed-@-metrics.tsv NARX-R-independent-u=$(ABL_DIR)/seed-@-metrics.tsv
MACROS += results/macros/$(TAB1).tex
TABLES += results/macros/$(TAB1)-rows.tex
CHECK_DEPS += results/$(TAB1).tsv
table1: results/$(TAB1).tsv
.PHONY: table1
