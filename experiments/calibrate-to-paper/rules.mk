# CALIBRATION (looks at the testing block; never feeds the principled column).
# `make calibrate` reruns the search in results/calibrate/ and copies the
# chosen settings and the search table into this directory, where they are
# committed; `make paper` only reads them (no rule here rebuilds them, so a
# fresh checkout never reruns the search).
CAL := calibrate-to-paper
CAL_EXP := experiments/$(CAL)
CAL_SEARCH := $(CAL_EXP)/search.tsv
CAL_W := results/calibrate
CAL_SEEDLIST := $(subst $(space),$(comma),$(strip $(CAL_SEEDS)))
CAL_LEVELS := 0.03 0.035 0.04 0.045 0.05
CAL_FORMS := relative mean
CAL_ADOPTED := 0.05-relative
CAL_READINGS := $(foreach f,$(CAL_FORMS),$(foreach l,$(CAL_LEVELS),$(l)-$(f)))
CAL_RECORDS := $(foreach r,$(CAL_READINGS),$(CAL_SEEDS:%=$(CAL_W)/records/$(r)-seed-%.tsv))

# A record of the search: LEVEL-FORM-seed-S.
$(CAL_W)/records/%.tsv: $(PCSIM)
	$(call msg,RUN,pcsim $*)
	$(Q)mkdir -p $(@D)
	$(Q)set -- $(subst -, ,$*); $(call timed,calibrate-to-paper-search) $(PCSIM) --noise $$1 --noise-form $$2 --seed $$4 -o $@

# Stage 1: NARX-R's small grid at every reading.
define cal_screen
$(CAL_W)/screen-$(1).tsv: $(B)/exp/$(CAL) $(CAL_SEEDS:%=$(CAL_W)/records/$(1)-seed-%.tsv)
	$$(call msg,CALIB,screen NARX-R $(1))
	$$(Q)set -- $(subst -, ,$(1)); $$(call timed,calibrate-to-paper-search) $(B)/exp/$(CAL) run narx screen $$$$1 $$$$2 $(CAL_SEEDLIST) $(CAL_W)/records/$(1)-seed-@.tsv $$@
endef
$(foreach r,$(CAL_READINGS),$(eval $(call cal_screen,$(r))))
CAL_SCREENS := $(CAL_READINGS:%=$(CAL_W)/screen-%.tsv)

# The readings ranked by NARX-R's best distance.
$(CAL_W)/readings.tsv: $(B)/exp/$(CAL) $(TAB1_PAPER) $(CAL_SCREENS)
	$(call msg,CALIB,rank readings)
	$(Q)$(B)/exp/$(CAL) rank $(TAB1_PAPER) $(CAL_SCREENS) > $@.tmp && mv $@.tmp $@

# Stage 2: the full grids at the best readings (slots 1-2; Elman at slot 1)
# and at the adopted reading.  Each job looks its reading up in readings.tsv.
cal_reading = $(if $(filter adopted,$(1)),echo $(subst -, ,$(CAL_ADOPTED)),sed -n '$(1)p' $(CAL_W)/readings.tsv | cut -f1,2)
define cal_full
$(CAL_W)/full-$(1)-$(2).tsv: $(B)/exp/$(CAL) $(CAL_W)/readings.tsv $(CAL_RECORDS)
	$$(call msg,CALIB,$(1) at reading $(2))
	$$(Q)set -- $$$$($(call cal_reading,$(2))); $$(call timed,calibrate-to-paper-search) $(B)/exp/$(CAL) run $(1) full $$$$1 $$$$2 $(CAL_SEEDLIST) $(CAL_W)/records/$$$$1-$$$$2-seed-@.tsv $$@
endef
CAL_FULL :=
$(foreach m,narx bp,$(foreach s,1 2 adopted,$(eval $(call cal_full,$(m),$(s)))$(eval CAL_FULL += $(CAL_W)/full-$(m)-$(s).tsv)))
$(foreach s,1 adopted,$(eval $(call cal_full,elman,$(s)))$(eval CAL_FULL += $(CAL_W)/full-elman-$(s).tsv))

$(CAL_W)/chosen.tsv $(CAL_W)/search.tsv &: $(B)/exp/$(CAL) $(TAB1_PAPER) $(CAL_SCREENS) $(CAL_FULL)
	$(call msg,CALIB,choose)
	$(Q)$(call timed,calibrate-to-paper-search) $(B)/exp/$(CAL) choose $(TAB1_PAPER) $(CAL_W)/chosen.tsv $(CAL_W)/search.tsv $(CAL_SCREENS) $(CAL_FULL)

# make calibrate: the search and the Elman start counts, then the committed
# copies; the wall time of the whole run goes into its provenance.
calibrate:
	$(Q)mkdir -p $(CAL_W) && date +%s > $(CAL_W)/calibrate.start
	$(Q)$(MAKE) --no-print-directory $(CAL_W)/chosen.tsv $(CAL_W)/search.tsv $(ES_W)/runs.tsv
	$(Q)end=$$(date +%s); start=$$(cat $(CAL_W)/calibrate.start); \
	{ cat $(CAL_W)/chosen.tsv; echo "# make calibrate wall time: $$((end - start)) s (make $(filter -j%,$(MAKEFLAGS)))"; } > $(CAL_CHOSEN).tmp && \
	mv $(CAL_CHOSEN).tmp $(CAL_CHOSEN) && cp $(CAL_W)/search.tsv $(CAL_SEARCH) && \
	cp $(ES_W)/runs.tsv $(ES_RUNS) && \
	echo "  calibrate: wrote $(CAL_CHOSEN), $(CAL_SEARCH), $(ES_RUNS) in $$((end - start)) s"
.PHONY: calibrate

# ---- make paper: the calibrated column, confirmed on all the seeds ----------
# For each seed, pcsim makes the record with the chosen data reading (shared by
# the three models) and pcfit fits each model with its chosen options.
cal_opts = $(shell awk -F'\t' -v m='$(1)' '$$1 == m { print $$$(2) }' $(CAL_CHOSEN) 2>/dev/null)
CAL_SIM_OPTS := $(call cal_opts,NARX-R,2)
$(call exp_out,$(CAL),$(CAL_RUN)/records/seed-%.tsv): $(PCSIM) $(CAL_CHOSEN)
	$(call msg,RUN,pcsim calibrated seed $*)
	$(Q)mkdir -p $(@D)
	$(Q)$(call timed,calibrate-to-paper) $(PCSIM) $(CAL_SIM_OPTS) --seed $* -o $@
# The same fit also keeps what the calibrated figures draw: its training curve
# (pcfit --curve) and its targets and outputs on the scaled output (pcfit
# --save-scaled -o, turned by `calibrate-to-paper figdata` into the outputs
# file of the principled figures: sample, block, target, output), so that the
# figures and the calibrated column of Table 1 are the same runs.
define cal_model
$(call exp_out,$(CAL),$(CAL_RUN)/$(1)/seed-%-metrics.tsv $(CAL_RUN)/$(1)/seed-%-outputs.tsv $(CAL_RUN)/$(1)/seed-%-curve.tsv): $(PCFIT) $(B)/exp/$(CAL) $(CAL_CHOSEN) $(CAL_RUN)/records/seed-%.tsv
	$$(call msg,FIT,calibrated $(1) seed $$*)
	$$(Q)mkdir -p $$(@D)
	$$(Q)p=$(CAL_RUN)/$(1)/seed-$$*; sh tools/timed.sh $(B)/timing/calibrate-to-paper/$(1)-seed-$$*.s $(PCFIT) $(call cal_opts,$(1),3) --seed $$* \
	  --curve $$$$p-curve.tsv --save-scaled -o $$$$p-predictions.tmp $(CAL_RUN)/records/seed-$$*.tsv > $$$$p-metrics.tsv.tmp && \
	  $(B)/exp/$(CAL) figdata $$$$p-predictions.tmp $$$$p-outputs.tsv && rm -f $$$$p-predictions.tmp && \
	  mv $$$$p-metrics.tsv.tmp $$$$p-metrics.tsv || { rm -f $$$$p-predictions.tmp $$$$p-metrics.tsv.tmp; exit 1; }
endef
$(foreach m,NARX-R BP Elman-LM,$(eval $(call cal_model,$(m))))

$(call exp_out,$(CAL),results/macros/$(CAL).tex): $(B)/exp/$(CAL) $(call exp_in,$(CAL),$(CAL_CHOSEN) $(CAL_SEARCH) $(TAB1_PAPER))
	$(call msg,RUN,$(CAL) report)
	$(Q)mkdir -p $(@D)
	$(Q)$(call timed,calibrate-to-paper) $(B)/exp/$(CAL) report $(TAB1_PAPER) $(CAL_CHOSEN) $(CAL_SEARCH) $@
MACROS += results/macros/$(CAL).tex

# Experiment index (README.md, make list, the report's appendix); N = a seed.
calibrate-to-paper_ITEM := Table 1, calibrated column (beyond the paper; looks at the testing block)
calibrate-to-paper_TARGET := calibrate (the search); table1 (the confirmation)
