# Beyond the paper: NARX-R and the noise ceiling at several force-noise levels
# (the reading of "amplitude 5 %" the results depend on most); a few seeds each.
NS := noise-sensitivity
# 0.025 and 0.016667: the paper's "amplitude 5 %" read as two and as three
# standard deviations (NS_TAG names their macros in the report).
NS_LEVELS := 0 0.01 0.016667 0.02 0.025 0.03 0.035 0.04 0.045 0.05 0.1
NS_TAG_0.025 := =TwoSigma
NS_TAG_0.016667 := =ThreeSigma
NS_SEEDS := 1 2 3 4 5
NS_DIR := results/noise-levels
$(NS_DIR)/level-%.tsv: $(PCSIM) experiments/$(NS)/rules.mk
	$(call msg,RUN,pcsim $*)
	$(Q)mkdir -p $(@D)
	$(Q)$(call timed,noise-sensitivity) $(PCSIM) --noise $(word 1,$(subst -seed-, ,$*)) --seed $(word 2,$(subst -seed-, ,$*)) -o $@
$(NS_DIR)/narx-%-curve.tsv $(NS_DIR)/narx-%-outputs.tsv $(NS_DIR)/narx-%-metrics.tsv $(NS_DIR)/narx-%-freerun-metrics.tsv $(NS_DIR)/narx-%-macros.tex: $(B)/exp/fig07-narx-training $(NS_DIR)/level-%.tsv $(call exp_in,$(NS),$(SEL_CHOSEN))
	$(call msg,TRAIN,NARX-R noise $*)
	$(Q)$(call timed,noise-sensitivity) $(B)/exp/fig07-narx-training $(word 2,$(subst -seed-, ,$*)) $(NS_DIR)/level-$*.tsv $(SEL_CHOSEN) $(NS_DIR)/narx-$*
define ns_level
$(NS_DIR)/ceiling-$(1).tsv $(NS_DIR)/ceiling-$(1).tex &: $(B)/exp/noise-ceiling $(NS_SEEDS:%=$(NS_DIR)/level-$(1)-seed-%.tsv)
	$$(call msg,RUN,noise-ceiling level $(1))
	$$(Q)$$(call timed,noise-sensitivity) $(B)/exp/noise-ceiling $(NS_DIR)/ceiling-$(1).tsv $(NS_DIR)/ceiling-$(1).tex $(NS_SEEDS:%=$(NS_DIR)/level-$(1)-seed-%.tsv)
endef
$(foreach l,$(NS_LEVELS),$(eval $(call ns_level,$(l))))
NS_INPUTS := $(foreach l,$(NS_LEVELS),$(NS_DIR)/ceiling-$(l).tsv $(NS_SEEDS:%=$(NS_DIR)/narx-$(l)-seed-%-metrics.tsv))
# Of the per-level records and fits, the adopted level's stand for all.
noise-sensitivity_OUT += $(NS_DIR)/level-0.05-seed-N.tsv $(NS_DIR)/narx-0.05-seed-N-metrics.tsv
$(call exp_out,$(NS),results/$(NS).tsv results/macros/$(NS).tex) &: $(B)/exp/$(NS) $(call exp_in,$(NS),$(TAB1_PAPER)) $(NS_INPUTS)
	$(call msg,RUN,$(NS))
	$(Q)mkdir -p results/macros
	$(Q)$(call timed,noise-sensitivity) $(B)/exp/$(NS) $(TAB1_PAPER) results/$(NS).tsv results/macros/$(NS).tex $(subst $(space),$(comma),$(strip $(NS_SEEDS))) \
	  $(foreach l,$(NS_LEVELS),$(l)=$(NS_DIR)/narx-$(l)-seed-@-metrics.tsv=$(NS_DIR)/ceiling-$(l).tsv$(NS_TAG_$(l)))
$(NS)_DATA := results/$(NS).tsv experiments/table1-model-comparison/paper-table1.tsv
MACROS += results/macros/$(NS).tex
noise: figures/$(NS).pdf figures/$(NS)-standalone.pdf
.PHONY: noise

# Experiment index (README.md, make list, the report's appendix); N = a seed.
noise-sensitivity_ITEM := beyond the paper (the noise level)
noise-sensitivity_TARGET := noise
