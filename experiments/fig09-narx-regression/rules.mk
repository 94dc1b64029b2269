# Figure 9: regression of NARX-R, canonical seed (no retraining: reads the training
# experiment's outputs file).
results/fig09-narx-regression.gp results/macros/fig09-narx-regression.tex &: $(B)/exp/fig09-narx-regression $(NARX_DIR)/seed-$(CANONICAL_SEED)-outputs.tsv
	$(call msg,RUN,fig09-narx-regression)
	$(Q)mkdir -p results/macros
	$(Q)$(call timed,fig09-narx-regression) $(B)/exp/fig09-narx-regression $(NARX_DIR)/seed-$(CANONICAL_SEED)-outputs.tsv results/fig09-narx-regression.gp results/macros/fig09-narx-regression.tex
fig09-narx-regression_DATA := results/fig09-narx-regression.gp $(NARX_DIR)/seed-$(CANONICAL_SEED)-outputs.tsv
MACROS += results/macros/fig09-narx-regression.tex
fig09: figures/fig09-narx-regression.pdf figures/fig09-narx-regression-standalone.pdf
.PHONY: fig09

# Experiment index (README.md, make list, the report's appendix); N = a seed.
fig09-narx-regression_ITEM := Figure 9
fig09-narx-regression_TARGET := fig09
fig09-narx-regression_IN := results/models/narx-r/seed-N-outputs.tsv
fig09-narx-regression_OUT := results/fig09-narx-regression.gp results/macros/fig09-narx-regression.tex figures/fig09-narx-regression.pdf figures/fig09-narx-regression-standalone.pdf
