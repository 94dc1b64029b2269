# Figure 11: series of NARX-R, canonical seed (no retraining: reads the training
# experiment's outputs file).
results/fig11-narx-outputs.tsv results/macros/fig11-narx-outputs.tex &: $(B)/exp/fig11-narx-outputs $(NARX_DIR)/seed-$(CANONICAL_SEED)-outputs.tsv
	$(call msg,RUN,fig11-narx-outputs)
	$(Q)mkdir -p results/macros
	$(Q)$(call timed,fig11-narx-outputs) $(B)/exp/fig11-narx-outputs $(NARX_DIR)/seed-$(CANONICAL_SEED)-outputs.tsv results/fig11-narx-outputs.tsv results/macros/fig11-narx-outputs.tex
fig11-narx-outputs_DATA := results/fig11-narx-outputs.tsv $(NARX_DIR)/seed-$(CANONICAL_SEED)-outputs.tsv
MACROS += results/macros/fig11-narx-outputs.tex
fig11: figures/fig11-narx-outputs.pdf figures/fig11-narx-outputs-standalone.pdf
.PHONY: fig11

# Experiment index (README.md, make list, the report's appendix); N = a seed.
fig11-narx-outputs_ITEM := Figure 11
fig11-narx-outputs_TARGET := fig11
fig11-narx-outputs_IN := results/models/narx-r/seed-N-outputs.tsv
fig11-narx-outputs_OUT := results/fig11-narx-outputs.tsv results/macros/fig11-narx-outputs.tex figures/fig11-narx-outputs.pdf figures/fig11-narx-outputs-standalone.pdf
