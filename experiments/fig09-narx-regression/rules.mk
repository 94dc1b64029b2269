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
