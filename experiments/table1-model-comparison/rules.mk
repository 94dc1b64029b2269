# Table 1: every model's metrics over all seeds against the paper's values.
TAB1 := table1-model-comparison
$(call exp_out,$(TAB1),results/$(TAB1).tsv results/macros/$(TAB1).tex results/macros/$(TAB1)-rows.tex) &: $(B)/exp/$(TAB1) $(TAB1_PAPER) $(BP_METRICS) $(ELMAN_METRICS) $(NARX_METRICS) $(ARX_METRICS) $(ABL_METRICS) $(HARM_METRICS) $(ES_DIR)/done.stamp $(CAL_METRICS) $(RECORDS) $(SEEDS:%=$(CAL_RUN)/records/seed-%.tsv)
	$(call msg,RUN,$(TAB1))
	$(Q)mkdir -p results/macros
	$(Q)$(call timed,table1-model-comparison) $(B)/exp/$(TAB1) $(TAB1_PAPER) results/$(TAB1).tsv results/macros/$(TAB1).tex results/macros/$(TAB1)-rows.tex \
	  $(CANONICAL_SEED) $(subst $(space),$(comma),$(strip $(SEEDS))) \
	  BP=$(BP_DIR)/seed-@-metrics.tsv Elman-LM=$(ELMAN_DIR)/static-seed-@-metrics.tsv \
	  NARX-R=$(NARX_DIR)/seed-@-metrics.tsv Elman-LM-exact=$(ES_DIR)/nw-exact-u-seed-@-metrics.tsv \
	  Elman-oscillator=$(ES_DIR)/$(ES_TABLE_START)-u-seed-@-metrics.tsv \
	  Elman-oscillator-zero-input=$(ES_DIR)/$(ES_TABLE_START)-zero-seed-@-metrics.tsv \
	  NARX-R-freerun=$(NARX_DIR)/seed-@-freerun-metrics.tsv \
	  ARX-linear=$(ARX_DIR)/seed-@-metrics.tsv NARX-R-independent-u=$(ABL_DIR)/seed-@-metrics.tsv \
	  harmonic-time=$(HARM_DIR)/seed-@-metrics.tsv \
	  $(foreach m,BP Elman-LM NARX-R,cal:$(m)=$(CAL_RUN)/$(m)/seed-@-metrics.tsv) \
	  unsearched:$(subst $(space),$(comma),$(strip $(filter-out $(CAL_SEEDS),$(SEEDS)))) \
	  pair:NARX-R:ARX-linear pair:NARX-R:NARX-R-independent-u pair:harmonic-time:NARX-R \
	  pair:NARX-R:Elman-LM pair:Elman-LM:BP pair:Elman-oscillator:Elman-oscillator-zero-input \
	  range:results/records/seed-@.tsv calrange:$(CAL_RUN)/records/seed-@.tsv
MACROS += results/macros/$(TAB1).tex
TABLES += results/macros/$(TAB1)-rows.tex
CHECK_DEPS += results/$(TAB1).tsv
table1: results/$(TAB1).tsv
.PHONY: table1

# Experiment index (README.md, make list, the report's appendix); N = a seed.
table1-model-comparison_ITEM := Table 1
table1-model-comparison_TARGET := table1
# Of the per-seed metrics files, NARX-R's principled and calibrated ones stand for all.
table1-model-comparison_IN += experiments/table1-model-comparison/paper-table1.tsv results/models/narx-r/seed-N-metrics.tsv results/calibrated/NARX-R/seed-N-metrics.tsv
