# Hyper-parameter selection on the training block of the canonical record.
SEL := select-hyperparameters
results/$(SEL).tsv $(SEL_CHOSEN) results/macros/$(SEL).tex &: $(B)/exp/$(SEL) $(FIG04_REC)
	$(call msg,RUN,$(SEL))
	$(Q)mkdir -p results/macros
	$(Q)$(call timed,select-hyperparameters) $(B)/exp/$(SEL) $(FIG04_REC) results/$(SEL).tsv $(SEL_CHOSEN) results/macros/$(SEL).tex
MACROS += results/macros/$(SEL).tex
select: $(SEL_CHOSEN)
.PHONY: select
