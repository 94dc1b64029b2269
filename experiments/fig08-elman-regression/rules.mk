# Figure 8: regression of Elman-LM (static Jacobian), canonical seed (no retraining: reads the training
# experiment's outputs file).
results/fig08-elman-regression.gp results/macros/fig08-elman-regression.tex &: $(B)/exp/fig08-elman-regression $(ELMAN_DIR)/static-seed-$(CANONICAL_SEED)-outputs.tsv
	$(call msg,RUN,fig08-elman-regression)
	$(Q)mkdir -p results/macros
	$(Q)$(call timed,fig08-elman-regression) $(B)/exp/fig08-elman-regression $(ELMAN_DIR)/static-seed-$(CANONICAL_SEED)-outputs.tsv results/fig08-elman-regression.gp results/macros/fig08-elman-regression.tex
fig08-elman-regression_DATA := results/fig08-elman-regression.gp $(ELMAN_DIR)/static-seed-$(CANONICAL_SEED)-outputs.tsv
MACROS += results/macros/fig08-elman-regression.tex
# Its companion in the CALIBRATED reading: the same data of the canonical seed's
# calibrated run (experiments/calibrate-to-paper; Table 1's calibrated column).
FIG08_ELMAN_REGRESSION_CAL_IN := $(CAL_RUN)/Elman-LM/seed-$(CANONICAL_SEED)-outputs.tsv
results/fig08-elman-regression-calibrated.gp results/macros/fig08-elman-regression-calibrated.tex &: $(B)/exp/fig08-elman-regression $(FIG08_ELMAN_REGRESSION_CAL_IN)
	$(call msg,RUN,fig08-elman-regression calibrated)
	$(Q)mkdir -p results/macros
	$(Q)$(call timed,fig08-elman-regression) $(B)/exp/fig08-elman-regression --calibrated $(FIG08_ELMAN_REGRESSION_CAL_IN) results/fig08-elman-regression-calibrated.gp results/macros/fig08-elman-regression-calibrated.tex
fig08-elman-regression-calibrated_DATA := results/fig08-elman-regression-calibrated.gp $(FIG08_ELMAN_REGRESSION_CAL_IN)
MACROS += results/macros/fig08-elman-regression-calibrated.tex
fig08: figures/fig08-elman-regression.pdf figures/fig08-elman-regression-standalone.pdf fig08-calibrated
fig08-calibrated: figures/fig08-elman-regression-calibrated.pdf figures/fig08-elman-regression-calibrated-standalone.pdf
.PHONY: fig08 fig08-calibrated

# Experiment index (README.md, make list, the report's appendix); N = a seed.
fig08-elman-regression_ITEM := Figure 8 and its calibrated companion
fig08-elman-regression_TARGET := fig08 (both readings); fig08-calibrated (the calibrated one)
fig08-elman-regression_IN := results/models/elman/static-seed-N-outputs.tsv results/calibrated/Elman-LM/seed-N-outputs.tsv
fig08-elman-regression_OUT := results/fig08-elman-regression.gp results/macros/fig08-elman-regression.tex figures/fig08-elman-regression.pdf figures/fig08-elman-regression-standalone.pdf results/fig08-elman-regression-calibrated.gp results/macros/fig08-elman-regression-calibrated.tex figures/fig08-elman-regression-calibrated.pdf figures/fig08-elman-regression-calibrated-standalone.pdf
