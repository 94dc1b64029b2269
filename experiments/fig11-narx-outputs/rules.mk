# Figure 11: series of NARX-R, canonical seed (no retraining: reads the training
# experiment's outputs file).
results/fig11-narx-outputs.tsv results/macros/fig11-narx-outputs.tex &: $(B)/exp/fig11-narx-outputs $(NARX_DIR)/seed-$(CANONICAL_SEED)-outputs.tsv
	$(call msg,RUN,fig11-narx-outputs)
	$(Q)mkdir -p results/macros
	$(Q)$(call timed,fig11-narx-outputs) $(B)/exp/fig11-narx-outputs $(NARX_DIR)/seed-$(CANONICAL_SEED)-outputs.tsv results/fig11-narx-outputs.tsv results/macros/fig11-narx-outputs.tex
fig11-narx-outputs_DATA := results/fig11-narx-outputs.tsv $(NARX_DIR)/seed-$(CANONICAL_SEED)-outputs.tsv
MACROS += results/macros/fig11-narx-outputs.tex
# Its companion in the CALIBRATED reading: the same data of the canonical seed's
# calibrated run (experiments/calibrate-to-paper; Table 1's calibrated column).
FIG11_NARX_OUTPUTS_CAL_IN := $(CAL_RUN)/NARX-R/seed-$(CANONICAL_SEED)-outputs.tsv
results/fig11-narx-outputs-calibrated.tsv results/macros/fig11-narx-outputs-calibrated.tex &: $(B)/exp/fig11-narx-outputs $(FIG11_NARX_OUTPUTS_CAL_IN)
	$(call msg,RUN,fig11-narx-outputs calibrated)
	$(Q)mkdir -p results/macros
	$(Q)$(call timed,fig11-narx-outputs) $(B)/exp/fig11-narx-outputs --calibrated $(FIG11_NARX_OUTPUTS_CAL_IN) results/fig11-narx-outputs-calibrated.tsv results/macros/fig11-narx-outputs-calibrated.tex
fig11-narx-outputs-calibrated_DATA := results/fig11-narx-outputs-calibrated.tsv $(FIG11_NARX_OUTPUTS_CAL_IN)
MACROS += results/macros/fig11-narx-outputs-calibrated.tex
fig11: figures/fig11-narx-outputs.pdf figures/fig11-narx-outputs-standalone.pdf fig11-calibrated
fig11-calibrated: figures/fig11-narx-outputs-calibrated.pdf figures/fig11-narx-outputs-calibrated-standalone.pdf
.PHONY: fig11 fig11-calibrated

# Experiment index (README.md, make list, the report's appendix); N = a seed.
fig11-narx-outputs_ITEM := Figure 11 and its calibrated companion
fig11-narx-outputs_TARGET := fig11 (both readings); fig11-calibrated (the calibrated one)
fig11-narx-outputs_IN := results/models/narx-r/seed-N-outputs.tsv results/calibrated/NARX-R/seed-N-outputs.tsv
fig11-narx-outputs_OUT := results/fig11-narx-outputs.tsv results/macros/fig11-narx-outputs.tex figures/fig11-narx-outputs.pdf figures/fig11-narx-outputs-standalone.pdf results/fig11-narx-outputs-calibrated.tsv results/macros/fig11-narx-outputs-calibrated.tex figures/fig11-narx-outputs-calibrated.pdf figures/fig11-narx-outputs-calibrated-standalone.pdf
