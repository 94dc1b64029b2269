# Figure 10: series of Elman-LM (static Jacobian), canonical seed (no
# retraining: reads the training experiment's outputs file).
$(eval $(call canonical_figure,fig10-elman-outputs,fig10,tsv,$(ELMAN_DIR)/static-,Elman-LM))

# Experiment index (README.md, make list, the report's appendix); N = a seed.
fig10-elman-outputs_ITEM := Figure 10 and its calibrated companion
fig10-elman-outputs_TARGET := fig10 (both readings); fig10-calibrated (the calibrated one)
