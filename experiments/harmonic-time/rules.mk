# Beyond the paper: the force as a function of time alone (harmonics of half
# the span frequency), per seed.
HARM_DIR := results/models/harmonic-time
$(HARM_DIR)/seed-%-metrics.tsv: $(B)/exp/harmonic-time results/records/seed-%.tsv
	$(call msg,FIT,harmonic-time seed $*)
	$(Q)mkdir -p $(HARM_DIR)
	$(Q)$(call timed,harmonic-time) $(B)/exp/harmonic-time $* results/records/seed-$*.tsv $(HARM_DIR)/seed-$*
HARM_METRICS := $(SEEDS:%=$(HARM_DIR)/seed-%-metrics.tsv)
harmonic: $(HARM_METRICS)
.PHONY: harmonic
