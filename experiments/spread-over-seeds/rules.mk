# Beyond the paper: every model's testing metrics for every seed, against the
# noise floor and the information ceilings.
SPREAD := spread-over-seeds
SPREAD_MODELS := BP=$(BP_DIR)/seed-@-metrics.tsv Elman-LM=$(ELMAN_DIR)/static-seed-@-metrics.tsv \
  Elman-exact=$(ES_DIR)/nw-exact-u-seed-@-metrics.tsv NARX-R=$(NARX_DIR)/seed-@-metrics.tsv \
  NARX-free-run=$(NARX_DIR)/seed-@-freerun-metrics.tsv linear-ARX=$(ARX_DIR)/seed-@-metrics.tsv \
  NARX-indep.-u=$(ABL_DIR)/seed-@-metrics.tsv harmonic-time=$(HARM_DIR)/seed-@-metrics.tsv \
  Elman-osc.=$(ES_DIR)/$(ES_TABLE_START)-u-seed-@-metrics.tsv \
  Elman-osc.-zero-u=$(ES_DIR)/$(ES_TABLE_START)-zero-seed-@-metrics.tsv
$(call exp_out,$(SPREAD),results/$(SPREAD).tsv results/$(SPREAD).gp results/macros/$(SPREAD).tex) &: $(B)/exp/$(SPREAD) results/noise-ceiling.tsv $(BP_METRICS) $(ELMAN_METRICS) $(NARX_METRICS) $(ARX_METRICS) $(ABL_METRICS) $(HARM_METRICS) $(ES_DIR)/done.stamp
	$(call msg,RUN,$(SPREAD))
	$(Q)mkdir -p results/macros
	$(Q)$(call timed,spread-over-seeds) $(B)/exp/$(SPREAD) results/noise-ceiling.tsv results/$(SPREAD).tsv results/macros/$(SPREAD).tex \
	  $(subst $(space),$(comma),$(strip $(SEEDS))) $(SPREAD_MODELS)
$(SPREAD)_DATA := results/$(SPREAD).tsv results/$(SPREAD).gp
MACROS += results/macros/$(SPREAD).tex
spread: figures/$(SPREAD).pdf figures/$(SPREAD)-standalone.pdf
.PHONY: spread

# Experiment index (README.md, make list, the report's appendix); N = a seed.
spread-over-seeds_ITEM := beyond the paper (the spread over seeds)
spread-over-seeds_TARGET := spread
# Of the per-seed metrics files, NARX-R's stands for all.
spread-over-seeds_IN += results/noise-ceiling.tsv results/models/narx-r/seed-N-metrics.tsv
