# Figure 10: series of Elman-LM (static Jacobian), canonical seed (no retraining: reads the training
# experiment's outputs file).
results/fig10-elman-outputs.tsv results/macros/fig10-elman-outputs.tex &: $(B)/exp/fig10-elman-outputs $(ELMAN_DIR)/static-seed-$(CANONICAL_SEED)-outputs.tsv
	$(call msg,RUN,fig10-elman-outputs)
	$(Q)mkdir -p results/macros
	$(Q)$(call timed,fig10-elman-outputs) $(B)/exp/fig10-elman-outputs $(ELMAN_DIR)/static-seed-$(CANONICAL_SEED)-outputs.tsv results/fig10-elman-outputs.tsv results/macros/fig10-elman-outputs.tex
fig10-elman-outputs_DATA := results/fig10-elman-outputs.tsv $(ELMAN_DIR)/static-seed-$(CANONICAL_SEED)-outputs.tsv
MACROS += results/macros/fig10-elman-outputs.tex
# Its companion in the CALIBRATED reading: the same data of the canonical seed's
# calibrated run (experiments/calibrate-to-paper; Table 1's calibrated column).
FIG10_ELMAN_OUTPUTS_CAL_IN := $(CAL_RUN)/Elman-LM/seed-$(CANONICAL_SEED)-outputs.tsv
results/fig10-elman-outputs-calibrated.tsv results/macros/fig10-elman-outputs-calibrated.tex &: $(B)/exp/fig10-elman-outputs $(FIG10_ELMAN_OUTPUTS_CAL_IN)
	$(call msg,RUN,fig10-elman-outputs calibrated)
	$(Q)mkdir -p results/macros
	$(Q)$(call timed,fig10-elman-outputs) $(B)/exp/fig10-elman-outputs --calibrated $(FIG10_ELMAN_OUTPUTS_CAL_IN) results/fig10-elman-outputs-calibrated.tsv results/macros/fig10-elman-outputs-calibrated.tex
fig10-elman-outputs-calibrated_DATA := results/fig10-elman-outputs-calibrated.tsv $(FIG10_ELMAN_OUTPUTS_CAL_IN)
MACROS += results/macros/fig10-elman-outputs-calibrated.tex
fig10: figures/fig10-elman-outputs.pdf figures/fig10-elman-outputs-standalone.pdf fig10-calibrated
fig10-calibrated: figures/fig10-elman-outputs-calibrated.pdf figures/fig10-elman-outputs-calibrated-standalone.pdf
.PHONY: fig10 fig10-calibrated

# Experiment index (README.md, make list, the report's appendix); N = a seed.
fig10-elman-outputs_ITEM := Figure 10 and its calibrated companion
fig10-elman-outputs_TARGET := fig10 (both readings); fig10-calibrated (the calibrated one)
fig10-elman-outputs_IN := results/models/elman/static-seed-N-outputs.tsv results/calibrated/Elman-LM/seed-N-outputs.tsv
fig10-elman-outputs_OUT := results/fig10-elman-outputs.tsv results/macros/fig10-elman-outputs.tex figures/fig10-elman-outputs.pdf figures/fig10-elman-outputs-standalone.pdf results/fig10-elman-outputs-calibrated.tsv results/macros/fig10-elman-outputs-calibrated.tex figures/fig10-elman-outputs-calibrated.pdf figures/fig10-elman-outputs-calibrated-standalone.pdf
