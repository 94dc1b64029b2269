# Beyond the paper: a linear ARX model with NARX-R's taps, per seed.
$(call exp_out,linear-arx-baseline,$(ARX_DIR)/seed-%-metrics.tsv): $(B)/exp/linear-arx-baseline $(call exp_in,linear-arx-baseline,results/records/seed-%.tsv)
	$(call msg,FIT,linear ARX seed $*)
	$(Q)mkdir -p $(ARX_DIR)
	$(Q)$(call timed,linear-arx-baseline) $(B)/exp/linear-arx-baseline $* results/records/seed-$*.tsv $(ARX_DIR)/seed-$*
arx: $(ARX_METRICS)
.PHONY: arx

# Experiment index (README.md, make list, the report's appendix); N = a seed.
linear-arx-baseline_ITEM := beyond the paper (Table 1 extra row)
linear-arx-baseline_TARGET := arx
