# Beyond the paper: the force as a function of time alone (harmonics of half
# the span frequency), per seed.
$(HARM_DIR)/seed-%-metrics.tsv: $(B)/exp/harmonic-time results/records/seed-%.tsv
	$(call msg,FIT,harmonic-time seed $*)
	$(Q)mkdir -p $(HARM_DIR)
	$(Q)$(call timed,harmonic-time) $(B)/exp/harmonic-time $* results/records/seed-$*.tsv $(HARM_DIR)/seed-$*
harmonic: $(HARM_METRICS)
.PHONY: harmonic

# Experiment index (README.md, make list, the report's appendix); N = a seed.
harmonic-time_ITEM := beyond the paper (Table 1 extra row)
harmonic-time_TARGET := harmonic
harmonic-time_IN := results/records/seed-N.tsv
harmonic-time_OUT := results/models/harmonic-time/seed-N-metrics.tsv
