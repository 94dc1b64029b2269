# BP trained once per seed; Figure 5 and Table 1 read the files.
BP_DIR := results/models/bp
$(BP_DIR)/seed-%-curve.tsv $(BP_DIR)/seed-%-outputs.tsv $(BP_DIR)/seed-%-metrics.tsv: $(B)/exp/fig05-bp-outputs results/records/seed-%.tsv $(SEL_CHOSEN)
	$(call msg,TRAIN,BP seed $*)
	$(Q)mkdir -p $(BP_DIR)
	$(Q)$(call timed,fig05-bp-outputs) $(B)/exp/fig05-bp-outputs $* results/records/seed-$*.tsv $(SEL_CHOSEN) $(BP_DIR)/seed-$*
BP_METRICS := $(SEEDS:%=$(BP_DIR)/seed-%-metrics.tsv)
fig05-bp-outputs_DATA := $(BP_DIR)/seed-$(CANONICAL_SEED)-outputs.tsv
fig05: figures/fig05-bp-outputs.pdf figures/fig05-bp-outputs-standalone.pdf
.PHONY: fig05
