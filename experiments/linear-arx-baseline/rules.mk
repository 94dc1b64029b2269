# Beyond the paper: a linear ARX model with NARX-R's taps, per seed.
ARX_DIR := results/models/linear-arx
$(ARX_DIR)/seed-%-metrics.tsv: $(B)/exp/linear-arx-baseline results/records/seed-%.tsv
	$(call msg,FIT,linear ARX seed $*)
	$(Q)mkdir -p $(ARX_DIR)
	$(Q)$(call timed,linear-arx-baseline) $(B)/exp/linear-arx-baseline $* results/records/seed-$*.tsv $(ARX_DIR)/seed-$*
ARX_METRICS := $(SEEDS:%=$(ARX_DIR)/seed-%-metrics.tsv)
arx: $(ARX_METRICS)
.PHONY: arx
