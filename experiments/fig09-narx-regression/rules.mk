# Figure 9: regression of NARX-R, canonical seed (no retraining: reads the training
# experiment's outputs file).
results/fig09-narx-regression.gp results/macros/fig09-narx-regression.tex &: $(B)/exp/fig09-narx-regression $(NARX_DIR)/seed-$(CANONICAL_SEED)-outputs.tsv
	$(call msg,RUN,fig09-narx-regression)
	$(Q)mkdir -p results/macros
	$(Q)$(call timed,fig09-narx-regression) $(B)/exp/fig09-narx-regression $(NARX_DIR)/seed-$(CANONICAL_SEED)-outputs.tsv results/fig09-narx-regression.gp results/macros/fig09-narx-regression.tex
fig09-narx-regression_DATA := results/fig09-narx-regression.gp $(NARX_DIR)/seed-$(CANONICAL_SEED)-outputs.tsv
MACROS += results/macros/fig09-narx-regression.tex
# Its companion in the CALIBRATED reading: the same data of the canonical seed's
# calibrated run (experiments/calibrate-to-paper; Table 1's calibrated column).
FIG09_NARX_REGRESSION_CAL_IN := $(CAL_RUN)/NARX-R/seed-$(CANONICAL_SEED)-outputs.tsv
results/fig09-narx-regression-calibrated.gp results/macros/fig09-narx-regression-calibrated.tex &: $(B)/exp/fig09-narx-regression $(FIG09_NARX_REGRESSION_CAL_IN)
	$(call msg,RUN,fig09-narx-regression calibrated)
	$(Q)mkdir -p results/macros
	$(Q)$(call timed,fig09-narx-regression) $(B)/exp/fig09-narx-regression --calibrated $(FIG09_NARX_REGRESSION_CAL_IN) results/fig09-narx-regression-calibrated.gp results/macros/fig09-narx-regression-calibrated.tex
fig09-narx-regression-calibrated_DATA := results/fig09-narx-regression-calibrated.gp $(FIG09_NARX_REGRESSION_CAL_IN)
MACROS += results/macros/fig09-narx-regression-calibrated.tex
fig09: figures/fig09-narx-regression.pdf figures/fig09-narx-regression-standalone.pdf fig09-calibrated
fig09-calibrated: figures/fig09-narx-regression-calibrated.pdf figures/fig09-narx-regression-calibrated-standalone.pdf
.PHONY: fig09 fig09-calibrated

# Experiment index (README.md, make list, the report's appendix); N = a seed.
fig09-narx-regression_ITEM := Figure 9 and its calibrated companion
fig09-narx-regression_TARGET := fig09 (both readings); fig09-calibrated (the calibrated one)
fig09-narx-regression_IN := results/models/narx-r/seed-N-outputs.tsv results/calibrated/NARX-R/seed-N-outputs.tsv
fig09-narx-regression_OUT := results/fig09-narx-regression.gp results/macros/fig09-narx-regression.tex figures/fig09-narx-regression.pdf figures/fig09-narx-regression-standalone.pdf results/fig09-narx-regression-calibrated.gp results/macros/fig09-narx-regression-calibrated.tex figures/fig09-narx-regression-calibrated.pdf figures/fig09-narx-regression-calibrated-standalone.pdf
