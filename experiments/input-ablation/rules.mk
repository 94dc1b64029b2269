# Beyond the paper: NARX-R trained on an input that carries no information.
$(call exp_out,input-ablation,$(ABL_DIR)/seed-%-metrics.tsv): $(B)/exp/input-ablation $(call exp_in,input-ablation,results/records/seed-%.tsv $(SEL_CHOSEN))
	$(call msg,TRAIN,NARX-R independent-u seed $*)
	$(Q)mkdir -p $(ABL_DIR)
	$(Q)$(call timed,input-ablation) $(B)/exp/input-ablation $* results/records/seed-$*.tsv $(SEL_CHOSEN) $(ABL_DIR)/seed-$*
ablation: $(ABL_METRICS)
.PHONY: ablation

# Experiment index (README.md, make list, the report's appendix); N = a seed.
input-ablation_ITEM := beyond the paper (Table 1 extra row)
input-ablation_TARGET := ablation
