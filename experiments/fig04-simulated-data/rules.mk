# Figure 4: the canonical simulated record (20 s at 100 Hz, seed
# CANONICAL_SEED) that every later experiment reads, its summary, its plot.
FIG04 := fig04-simulated-data

$(call exp_out,$(FIG04),$(FIG04_REC)): $(PCSIM) experiments/$(FIG04)/rules.mk | results
	$(call msg,RUN,pcsim --seed $(CANONICAL_SEED) -> $@)
	$(Q)$(call timed,fig04-simulated-data) $(PCSIM) --seed $(CANONICAL_SEED) -o $@

# One record per seed of the spread (seed CANONICAL_SEED gives the same bytes
# as the canonical record but for the commit line; tests/test_table1.sh checks it).
$(call exp_out,$(FIG04),results/records/seed-%.tsv): $(PCSIM) experiments/$(FIG04)/rules.mk
	$(call msg,RUN,pcsim --seed $*)
	$(Q)mkdir -p $(@D)
	$(Q)$(call timed,fig04-simulated-data) $(PCSIM) --seed $* -o $@

$(call exp_out,$(FIG04),results/$(FIG04)-summary.tsv results/macros/$(FIG04).tex) &: $(B)/exp/$(FIG04) $(FIG04_REC)
	$(call msg,RUN,$(FIG04))
	$(Q)mkdir -p results/macros
	$(Q)$(call timed,fig04-simulated-data) $(B)/exp/$(FIG04) $(FIG04_REC) results/$(FIG04)-summary.tsv results/macros/$(FIG04).tex

$(FIG04)_DATA := $(FIG04_REC)
MACROS += results/macros/$(FIG04).tex
fig04: figures/$(FIG04).pdf figures/$(FIG04)-standalone.pdf results/macros/$(FIG04).tex
.PHONY: fig04

# Experiment index (README.md, make list, the report's appendix); N = a seed.
fig04-simulated-data_ITEM := Figure 4
fig04-simulated-data_TARGET := fig04
# pcsim makes the records from its defaults: its source is the input.
fig04-simulated-data_IN += src/tools/pcsim.c
