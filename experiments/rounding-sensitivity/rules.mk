# Beyond the paper: what the BLAS kernels change.  `make rounding` rebuilds
# Table 1's principled column (the hyper-parameter selection, BP, Elman-LM,
# NARX-R) and calibrated column (BP, Elman-LM, NARX-R), and the exact-Jacobian
# Elman-LM extra row, for every seed under each OpenBLAS core type of RS_CORES,
# with the programs and options make paper uses, in $(B)/rounding/CORE/
# (outside results/, which holds the results of one core type), and copies
# every run's numbers into experiments/rounding-sensitivity/runs.tsv, which is
# committed (too slow for make paper; the committed run's wall time is its
# last line); make paper only reads it and writes the comparison, and make
# check compares make paper's own runs with the committed runs of the same
# core type.
RS := rounding-sensitivity
RS_EXP := experiments/$(RS)
RS_RUNS := $(RS_EXP)/runs.tsv
RS_TOL := $(RS_EXP)/tolerance.tsv
RS_W := $(B)/rounding
# Prescott: the generic x86-64 kernels (every x86-64 CPU has them); Haswell:
# AVX2 and FMA; SkylakeX: AVX-512 (what OpenBLAS picks on the reference CPU).
RS_CORES ?= Prescott Haswell SkylakeX
RS_SEEDLIST := $(subst $(space),$(comma),$(strip $(SEEDS)))
RS_MODELS := bp elman-static elman-exact narx cal-BP cal-Elman-LM cal-NARX-R

# $(call rs_core,CORE): the runs of one core type.  Each program runs with
# OPENBLAS_CORETYPE=CORE; the collect step checks that OpenBLAS ran that core
# (the provenance lines), so a CPU without it stops the run with a message.
define rs_core
$(RS_W)/$(1)/select.tsv $(RS_W)/$(1)/select-chosen.txt $(RS_W)/$(1)/select.tex &: $(B)/exp/select-hyperparameters $(FIG04_REC)
	$$(call msg,RS,$(1) select-hyperparameters)
	$$(Q)mkdir -p $(RS_W)/$(1)
	$$(Q)OPENBLAS_CORETYPE=$(1) $$(call timed,rounding-sensitivity-runs-$(1)) $(B)/exp/select-hyperparameters $(FIG04_REC) $(RS_W)/$(1)/select.tsv $(RS_W)/$(1)/select-chosen.txt $(RS_W)/$(1)/select.tex
$(RS_W)/$(1)/bp-seed-%-curve.tsv $(RS_W)/$(1)/bp-seed-%-outputs.tsv $(RS_W)/$(1)/bp-seed-%-metrics.tsv: $(B)/exp/fig05-bp-outputs results/records/seed-%.tsv $(RS_W)/$(1)/select-chosen.txt
	$$(call msg,RS,$(1) BP seed $$*)
	$$(Q)OPENBLAS_CORETYPE=$(1) $$(call timed,rounding-sensitivity-runs-$(1)) $(B)/exp/fig05-bp-outputs $$* results/records/seed-$$*.tsv $(RS_W)/$(1)/select-chosen.txt $(RS_W)/$(1)/bp-seed-$$*
$(RS_W)/$(1)/narx-seed-%-curve.tsv $(RS_W)/$(1)/narx-seed-%-outputs.tsv $(RS_W)/$(1)/narx-seed-%-metrics.tsv $(RS_W)/$(1)/narx-seed-%-freerun-metrics.tsv $(RS_W)/$(1)/narx-seed-%-macros.tex: $(B)/exp/fig07-narx-training results/records/seed-%.tsv $(RS_W)/$(1)/select-chosen.txt
	$$(call msg,RS,$(1) NARX-R seed $$*)
	$$(Q)OPENBLAS_CORETYPE=$(1) $$(call timed,rounding-sensitivity-runs-$(1)) $(B)/exp/fig07-narx-training $$* results/records/seed-$$*.tsv $(RS_W)/$(1)/select-chosen.txt $(RS_W)/$(1)/narx-seed-$$*
$(RS_W)/$(1)/elman-%-curve.tsv $(RS_W)/$(1)/elman-%-outputs.tsv $(RS_W)/$(1)/elman-%-metrics.tsv $(RS_W)/$(1)/elman-%-macros.tex: $(B)/exp/fig06-elman-training $(RECORDS)
	$$(call msg,RS,$(1) Elman-LM $$*)
	$$(Q)mkdir -p $(RS_W)/$(1)
	$$(Q)set -- $$(subst -seed-, ,$$*); OPENBLAS_CORETYPE=$(1) $$(call timed,rounding-sensitivity-runs-$(1)) $(B)/exp/fig06-elman-training $$$$2 results/records/seed-$$$$2.tsv $$$$1 $(RS_W)/$(1)/elman-$$*
$(RS_W)/$(1)/cal-%.tsv: $(PCFIT) $(CAL_CHOSEN) $(SEEDS:%=$(CAL_RUN)/records/seed-%.tsv)
	$$(call msg,RS,$(1) calibrated $$*)
	$$(Q)mkdir -p $(RS_W)/$(1)
	$$(Q)set -- $$(subst -seed-, ,$$*); OPENBLAS_CORETYPE=$(1) $$(call timed,rounding-sensitivity-runs-$(1)) $(PCFIT) $$$$(awk -F'\t' -v m="$$$$1" '$$$$1 == m { print $$$$3 }' $(CAL_CHOSEN)) --seed $$$$2 $(CAL_RUN)/records/seed-$$$$2.tsv > $$@.tmp && mv $$@.tmp $$@
$(RS_W)/$(1)/runs.tsv: $(B)/exp/$(RS) $(RS_W)/$(1)/select-chosen.txt \
    $(SEEDS:%=$(RS_W)/$(1)/bp-seed-%-metrics.tsv) $(SEEDS:%=$(RS_W)/$(1)/narx-seed-%-metrics.tsv) \
    $(SEEDS:%=$(RS_W)/$(1)/elman-static-seed-%-metrics.tsv) $(SEEDS:%=$(RS_W)/$(1)/elman-exact-seed-%-metrics.tsv) \
    $(foreach m,BP Elman-LM NARX-R,$(SEEDS:%=$(RS_W)/$(1)/cal-$(m)-seed-%.tsv))
	$$(call msg,RS,$(1) collect)
	$$(Q)$(B)/exp/$(RS) collect $$@ $(1) $(RS_SEEDLIST) select=$(RS_W)/$(1)/select-chosen.txt \
	  principled:BP=$(RS_W)/$(1)/bp-seed-@-metrics.tsv principled:Elman-LM=$(RS_W)/$(1)/elman-static-seed-@-metrics.tsv \
	  principled:NARX-R=$(RS_W)/$(1)/narx-seed-@-metrics.tsv extra:Elman-LM-exact=$(RS_W)/$(1)/elman-exact-seed-@-metrics.tsv \
	  $(foreach m,BP Elman-LM NARX-R,calibrated:$(m)=$(RS_W)/$(1)/cal-$(m)-seed-@.tsv)
endef
$(foreach c,$(RS_CORES),$(eval $(call rs_core,$(c))))

# make rounding: every core's runs, then the committed copy (with the wall time).
$(RS_W)/runs.tsv: $(RS_CORES:%=$(RS_W)/%/runs.tsv)
	$(Q){ sed -n '1,/^# openblas_threads:/p' $< | sed 's/^# openblas_core: .*/# openblas_core: per row (its first column, checked against the run'"'"'s own provenance)/'; \
	  echo "# rounding-sensitivity: Table 1's runs under the OpenBLAS core types $(RS_CORES) (one row per run)"; \
	  grep -h '^# core' $<; grep -hv '^#' $^; } > $@.tmp && mv $@.tmp $@
rounding:
	$(Q)mkdir -p $(RS_W) && date +%s > $(RS_W)/rounding.start
	$(Q)$(MAKE) --no-print-directory $(RS_W)/runs.tsv
	$(Q)end=$$(date +%s); start=$$(cat $(RS_W)/rounding.start); \
	{ cat $(RS_W)/runs.tsv; echo "# make rounding wall time: $$((end - start)) s (make $(filter -j%,$(MAKEFLAGS)))"; } > $(RS_RUNS).tmp && \
	mv $(RS_RUNS).tmp $(RS_RUNS) && echo "  rounding: wrote $(RS_RUNS) in $$((end - start)) s"
.PHONY: rounding

# make paper: the comparison, from the committed runs.
$(call exp_out,$(RS),results/$(RS).tsv results/$(RS)-changes.tsv results/macros/$(RS).tex results/macros/$(RS)-rows.tex) &: $(B)/exp/$(RS) $(call exp_in,$(RS),$(RS_RUNS) $(RS_TOL) $(TAB1_PAPER))
	$(call msg,RUN,$(RS) report)
	$(Q)mkdir -p results/macros
	$(Q)$(call timed,rounding-sensitivity) $(B)/exp/$(RS) report $(TAB1_PAPER) $(RS_RUNS) $(RS_TOL) results/$(RS).tsv results/$(RS)-changes.tsv results/macros/$(RS).tex results/macros/$(RS)-rows.tex
MACROS += results/macros/$(RS).tex
TABLES += results/macros/$(RS)-rows.tex
CHECK_DEPS += results/$(RS).tsv

# Experiment index (README.md, make list, the report's appendix); N = a seed.
rounding-sensitivity_ITEM := beyond the paper (what the BLAS kernels change; the reproducibility contract)
rounding-sensitivity_TARGET := rounding (the runs); paper (their comparison)
