# Figure 9: regression of NARX-R, canonical seed (no retraining: reads the
# training experiment's outputs file).
$(eval $(call canonical_figure,fig09-narx-regression,fig09,results/fig09-narx-regression.gp,$(NARX_DIR)/))

# Experiment index (README.md, make list, the report's appendix); N = a seed.
fig09-narx-regression_ITEM := Figure 9
fig09-narx-regression_TARGET := fig09
