# Hyper-parameter selection on the training block of the canonical record.
SEL := select-hyperparameters
$(call exp_out,$(SEL),results/$(SEL).tsv $(SEL_CHOSEN) results/macros/$(SEL).tex) &: $(B)/exp/$(SEL) $(call exp_in,$(SEL),$(FIG04_REC))
	$(call msg,RUN,$(SEL))
	$(Q)mkdir -p results/macros
	$(Q)$(call timed,select-hyperparameters) $(B)/exp/$(SEL) $(FIG04_REC) results/$(SEL).tsv $(SEL_CHOSEN) results/macros/$(SEL).tex
MACROS += results/macros/$(SEL).tex
select: $(SEL_CHOSEN)
.PHONY: select

# Experiment index (README.md, make list, the report's appendix); N = a seed.
select-hyperparameters_ITEM := the choices the paper leaves open (Section 3.1)
select-hyperparameters_TARGET := select
