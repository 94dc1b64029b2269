# Figure 10: series of Elman-LM (static Jacobian), canonical seed (no
# retraining: reads the training experiment's outputs file).
$(eval $(call canonical_figure,fig10-elman-outputs,fig10,results/fig10-elman-outputs.tsv,$(ELMAN_DIR)/static-))

# Experiment index (README.md, make list, the report's appendix); N = a seed.
fig10-elman-outputs_ITEM := Figure 10
fig10-elman-outputs_TARGET := fig10
