# Beyond the paper: NARX-R trained on an input that carries no information.
ABL_DIR := results/models/narx-r-independent-u
$(ABL_DIR)/seed-%-metrics.tsv: $(B)/exp/input-ablation results/records/seed-%.tsv $(SEL_CHOSEN)
	$(call msg,TRAIN,NARX-R independent-u seed $*)
	$(Q)mkdir -p $(ABL_DIR)
	$(Q)$(call timed,input-ablation) $(B)/exp/input-ablation $* results/records/seed-$*.tsv $(SEL_CHOSEN) $(ABL_DIR)/seed-$*
ABL_METRICS := $(SEEDS:%=$(ABL_DIR)/seed-%-metrics.tsv)
ablation: $(ABL_METRICS)
.PHONY: ablation
