# Beyond the paper: Elman-LM from several starts, with u and with zeros, over
# the principled records.  Too slow for make paper: `make calibrate` runs it
# (results/elman-starts/) and copies the runs into this directory, where they
# are committed; make paper turns them into per-seed metrics and macros.
ES := elman-starts
ES_STARTS := 0 1 2 3
ES_SEEDLIST := $(subst $(space),$(comma),$(strip $(SEEDS)))
define es_run
$(ES_W)/run-$(1)-$(2).tsv: $(B)/exp/$(ES) $(RECORDS)
	$$(call msg,RUN,elman-starts start $(1) input $(2))
	$$(Q)mkdir -p $$(@D)
	$$(Q)$$(call timed,elman-starts-runs) $(B)/exp/$(ES) run $(1) $(2) $(ES_SEEDLIST) results/records/seed-@.tsv $$@
endef
ES_RUN_FILES :=
$(foreach s,$(ES_STARTS),$(foreach i,u zero,$(eval $(call es_run,$(s),$(i)))$(eval ES_RUN_FILES += $(ES_W)/run-$(s)-$(i).tsv)))
$(ES_W)/runs.tsv: $(ES_RUN_FILES)
	$(Q){ sed -n '1,/^# openblas_threads:/p' $<; echo "# Elman-LM from several starts (experiments/elman-starts), all runs"; grep -h "^# start" $<; grep -hv "^#" $^; } > $@.tmp && mv $@.tmp $@

# make paper: per-seed metrics files and macros from the committed runs.
$(ES_DIR)/done.stamp $(call exp_out,$(ES),results/macros/$(ES).tex) &: $(B)/exp/$(ES) $(call exp_in,$(ES),$(ES_RUNS))
	$(call msg,RUN,$(ES) report)
	$(Q)mkdir -p $(ES_DIR) results/macros
	$(Q)$(call timed,elman-starts) $(B)/exp/$(ES) report $(ES_RUNS) $(ES_DIR) results/macros/$(ES).tex && touch $(ES_DIR)/done.stamp
MACROS += results/macros/$(ES).tex

# Experiment index (README.md, make list, the report's appendix); N = a seed.
elman-starts_ITEM := beyond the paper (Elman start counts; Table 1 extra rows)
elman-starts_TARGET := calibrate (the runs); paper (their report)
# The runs read RECORDS, one per seed; of the per-seed metrics files that
# done.stamp stands for, the start Table 1 shows stands for all.
elman-starts_IN += results/records/seed-N.tsv
elman-starts_OUT := $(ES_DIR)/$(ES_TABLE_START)-u-seed-N-metrics.tsv $(elman-starts_OUT)
