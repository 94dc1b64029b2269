# BP trained once per seed; Figure 5 and Table 1 read the files.
$(BP_DIR)/seed-%-curve.tsv $(BP_DIR)/seed-%-outputs.tsv $(BP_DIR)/seed-%-metrics.tsv: $(B)/exp/fig05-bp-outputs results/records/seed-%.tsv $(SEL_CHOSEN)
	$(call msg,TRAIN,BP seed $*)
	$(Q)mkdir -p $(BP_DIR)
	$(Q)$(call timed,fig05-bp-outputs) $(B)/exp/fig05-bp-outputs $* results/records/seed-$*.tsv $(SEL_CHOSEN) $(BP_DIR)/seed-$*
fig05-bp-outputs_DATA := $(BP_DIR)/seed-$(CANONICAL_SEED)-outputs.tsv
# Its companion in the CALIBRATED reading: the canonical seed's calibrated BP
# run (experiments/calibrate-to-paper; Table 1's calibrated column).
fig05-bp-outputs-calibrated_DATA := $(CAL_RUN)/BP/seed-$(CANONICAL_SEED)-outputs.tsv
fig05: figures/fig05-bp-outputs.pdf figures/fig05-bp-outputs-standalone.pdf fig05-calibrated
fig05-calibrated: figures/fig05-bp-outputs-calibrated.pdf figures/fig05-bp-outputs-calibrated-standalone.pdf
.PHONY: fig05 fig05-calibrated

# Experiment index (README.md, make list, the report's appendix); N = a seed.
fig05-bp-outputs_ITEM := Figure 5 and its calibrated companion; Table 1, BP
fig05-bp-outputs_TARGET := fig05 (both readings); fig05-calibrated (the calibrated one)
fig05-bp-outputs_IN := results/records/seed-N.tsv results/select-hyperparameters-chosen.txt results/calibrated/BP/seed-N-outputs.tsv
fig05-bp-outputs_OUT := results/models/bp/seed-N-curve.tsv results/models/bp/seed-N-outputs.tsv results/models/bp/seed-N-metrics.tsv figures/fig05-bp-outputs.pdf figures/fig05-bp-outputs-standalone.pdf figures/fig05-bp-outputs-calibrated.pdf figures/fig05-bp-outputs-calibrated-standalone.pdf
