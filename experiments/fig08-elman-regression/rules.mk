# Figure 8: regression of Elman-LM (static Jacobian), canonical seed (no
# retraining: reads the training experiment's outputs file).
$(eval $(call canonical_figure,fig08-elman-regression,fig08,gp,$(ELMAN_DIR)/static-,Elman-LM))

# Experiment index (README.md, make list, the report's appendix); N = a seed.
fig08-elman-regression_ITEM := Figure 8 and its calibrated companion
fig08-elman-regression_TARGET := fig08 (both readings); fig08-calibrated (the calibrated one)
