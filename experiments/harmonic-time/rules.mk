# Beyond the paper: the force as a function of time alone (harmonics of half
# the span frequency), per seed.
$(call exp_out,harmonic-time,$(HARM_DIR)/seed-%-metrics.tsv): $(B)/exp/harmonic-time $(call exp_in,harmonic-time,results/records/seed-%.tsv)
	$(call msg,FIT,harmonic-time seed $*)
	$(Q)mkdir -p $(HARM_DIR)
	$(Q)$(call timed,harmonic-time) $(B)/exp/harmonic-time $* results/records/seed-$*.tsv $(HARM_DIR)/seed-$*
harmonic: $(HARM_METRICS)
.PHONY: harmonic

# Experiment index (README.md, make list, the report's appendix); N = a seed.
harmonic-time_ITEM := beyond the paper (Table 1 extra row)
harmonic-time_TARGET := harmonic
