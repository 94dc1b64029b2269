# Figure 11: series of NARX-R, canonical seed (no retraining: reads the
# training experiment's outputs file).
$(eval $(call canonical_figure,fig11-narx-outputs,fig11,tsv,$(NARX_DIR)/,NARX-R))

# Experiment index (README.md, make list, the report's appendix); N = a seed.
fig11-narx-outputs_ITEM := Figure 11 and its calibrated companion
fig11-narx-outputs_TARGET := fig11 (both readings); fig11-calibrated (the calibrated one)
