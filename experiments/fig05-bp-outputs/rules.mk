# BP trained once per seed; Figure 5 and Table 1 read the files.
$(BP_DIR)/seed-%-curve.tsv $(BP_DIR)/seed-%-outputs.tsv $(BP_DIR)/seed-%-metrics.tsv: $(B)/exp/fig05-bp-outputs results/records/seed-%.tsv $(SEL_CHOSEN)
	$(call msg,TRAIN,BP seed $*)
	$(Q)mkdir -p $(BP_DIR)
	$(Q)$(call timed,fig05-bp-outputs) $(B)/exp/fig05-bp-outputs $* results/records/seed-$*.tsv $(SEL_CHOSEN) $(BP_DIR)/seed-$*
fig05-bp-outputs_DATA := $(BP_DIR)/seed-$(CANONICAL_SEED)-outputs.tsv
fig05: figures/fig05-bp-outputs.pdf figures/fig05-bp-outputs-standalone.pdf
.PHONY: fig05

# Experiment index (README.md, make list, the report's appendix); N = a seed.
fig05-bp-outputs_ITEM := Figure 5; Table 1, BP
fig05-bp-outputs_TARGET := fig05
fig05-bp-outputs_IN := results/records/seed-N.tsv results/select-hyperparameters-chosen.txt
fig05-bp-outputs_OUT := results/models/bp/seed-N-curve.tsv results/models/bp/seed-N-outputs.tsv results/models/bp/seed-N-metrics.tsv figures/fig05-bp-outputs.pdf figures/fig05-bp-outputs-standalone.pdf
