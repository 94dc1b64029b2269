# Figure 9: regression of NARX-R, canonical seed (no retraining: reads the
# training experiment's outputs file).
$(eval $(call canonical_figure,fig09-narx-regression,fig09,gp,$(NARX_DIR)/,NARX-R))

# Experiment index (README.md, make list, the report's appendix); N = a seed.
fig09-narx-regression_ITEM := Figure 9 and its calibrated companion
fig09-narx-regression_TARGET := fig09 (both readings); fig09-calibrated (the calibrated one)
