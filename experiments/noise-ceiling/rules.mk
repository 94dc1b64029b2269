# Beyond the paper: the noise floor and the information ceiling of a model of
# the irregularity alone, per seed (oracles built from the simulator).
CEIL := noise-ceiling
$(call exp_out,$(CEIL),results/$(CEIL).tsv results/macros/$(CEIL).tex) &: $(B)/exp/$(CEIL) $(RECORDS)
	$(call msg,RUN,$(CEIL))
	$(Q)mkdir -p results/macros
	$(Q)$(call timed,noise-ceiling) $(B)/exp/$(CEIL) results/$(CEIL).tsv results/macros/$(CEIL).tex $(RECORDS)
MACROS += results/macros/$(CEIL).tex
ceiling: results/$(CEIL).tsv
.PHONY: ceiling

# Experiment index (README.md, make list, the report's appendix); N = a seed.
noise-ceiling_ITEM := beyond the paper (noise floor, information ceilings)
noise-ceiling_TARGET := ceiling
# RECORDS, one per seed.
noise-ceiling_IN += results/records/seed-N.tsv
