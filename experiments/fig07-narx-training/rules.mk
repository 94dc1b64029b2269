# NARX-R trained once per seed; Figures 7, 9 and 11 and Table 1 read the files.
$(NARX_DIR)/seed-%-curve.tsv $(NARX_DIR)/seed-%-outputs.tsv $(NARX_DIR)/seed-%-metrics.tsv $(NARX_DIR)/seed-%-freerun-metrics.tsv $(NARX_DIR)/seed-%-macros.tex: $(B)/exp/fig07-narx-training results/records/seed-%.tsv $(SEL_CHOSEN)
	$(call msg,TRAIN,NARX-R seed $*)
	$(Q)mkdir -p $(NARX_DIR)
	$(Q)$(call timed,fig07-narx-training) $(B)/exp/fig07-narx-training $* results/records/seed-$*.tsv $(SEL_CHOSEN) $(NARX_DIR)/seed-$*
fig07-narx-training_DATA := $(SEEDS:%=$(NARX_DIR)/seed-%-curve.tsv)
MACROS += $(NARX_DIR)/seed-$(CANONICAL_SEED)-macros.tex
fig07: figures/fig07-narx-training.pdf figures/fig07-narx-training-standalone.pdf
.PHONY: fig07

# Experiment index (README.md, make list, the report's appendix); N = a seed.
fig07-narx-training_ITEM := Figure 7; Table 1, NARX-R
fig07-narx-training_TARGET := fig07
fig07-narx-training_IN := results/records/seed-N.tsv results/select-hyperparameters-chosen.txt
fig07-narx-training_OUT := results/models/narx-r/seed-N-curve.tsv results/models/narx-r/seed-N-outputs.tsv results/models/narx-r/seed-N-metrics.tsv results/models/narx-r/seed-N-freerun-metrics.tsv figures/fig07-narx-training.pdf figures/fig07-narx-training-standalone.pdf
