# Elman-LM trained once per seed and Jacobian (static = faithful, exact =
# extra); Figures 6, 8 and 10 and Table 1 read the files.
ELMAN_DIR := results/models/elman
define elman_rule
$(ELMAN_DIR)/$(1)-seed-%-curve.tsv $(ELMAN_DIR)/$(1)-seed-%-outputs.tsv $(ELMAN_DIR)/$(1)-seed-%-metrics.tsv: $(B)/exp/fig06-elman-training results/records/seed-%.tsv
	$$(call msg,TRAIN,Elman-LM $(1) seed $$*)
	$$(Q)mkdir -p $(ELMAN_DIR)
	$$(Q)$(B)/exp/fig06-elman-training $$* results/records/seed-$$*.tsv $(1) $(ELMAN_DIR)/$(1)-seed-$$*
endef
$(eval $(call elman_rule,static))
$(eval $(call elman_rule,exact))
ELMAN_METRICS := $(SEEDS:%=$(ELMAN_DIR)/static-seed-%-metrics.tsv)
ELMAN_EXACT_METRICS := $(SEEDS:%=$(ELMAN_DIR)/exact-seed-%-metrics.tsv)
fig06-elman-training_DATA := $(SEEDS:%=$(ELMAN_DIR)/static-seed-%-curve.tsv) $(SEEDS:%=$(ELMAN_DIR)/exact-seed-%-curve.tsv)
fig06: figures/fig06-elman-training.pdf
.PHONY: fig06
