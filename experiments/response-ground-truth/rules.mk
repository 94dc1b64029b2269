# Beyond the paper: the simulator's true response to the irregularity (the
# kernel at every span phase, h-bar, the closed form, modes, linearity,
# one-sided contact).  One program, no input but the library.
RGT := response-ground-truth
RGT_OUT := $(foreach s,impulse frequency span modes speeds linearity contact,results/$(RGT)-$(s).tsv)
$(call exp_out,$(RGT),$(RGT_OUT) results/macros/$(RGT).tex) &: $(B)/exp/$(RGT) | results
	$(call msg,RUN,$(RGT))
	$(Q)mkdir -p results/macros
	$(Q)$(call timed,$(RGT)) $(B)/exp/$(RGT) results/$(RGT) results/macros/$(RGT).tex
$(RGT)_DATA := results/$(RGT)-impulse.tsv results/$(RGT)-frequency.tsv results/$(RGT)-modes.tsv results/$(RGT)-span.tsv
MACROS += results/macros/$(RGT).tex
truth: figures/$(RGT).pdf figures/$(RGT)-standalone.pdf results/macros/$(RGT).tex
.PHONY: truth

# Experiment index (README.md, make list, the report's appendix).
response-ground-truth_ITEM := beyond the paper (the true response to the irregularity)
response-ground-truth_TARGET := truth
# The program's only input is the library: the modules it rests on.
response-ground-truth_IN += src/sim/pc_kernel.c src/sim/pc_lti.c
