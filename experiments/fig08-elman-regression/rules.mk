# Figure 8: regression of Elman-LM (static Jacobian), canonical seed (no retraining: reads the training
# experiment's outputs file).
results/fig08-elman-regression.gp results/macros/fig08-elman-regression.tex &: $(B)/exp/fig08-elman-regression $(ELMAN_DIR)/static-seed-$(CANONICAL_SEED)-outputs.tsv
	$(call msg,RUN,fig08-elman-regression)
	$(Q)mkdir -p results/macros
	$(Q)$(call timed,fig08-elman-regression) $(B)/exp/fig08-elman-regression $(ELMAN_DIR)/static-seed-$(CANONICAL_SEED)-outputs.tsv results/fig08-elman-regression.gp results/macros/fig08-elman-regression.tex
fig08-elman-regression_DATA := results/fig08-elman-regression.gp $(ELMAN_DIR)/static-seed-$(CANONICAL_SEED)-outputs.tsv
MACROS += results/macros/fig08-elman-regression.tex
fig08: figures/fig08-elman-regression.pdf figures/fig08-elman-regression-standalone.pdf
.PHONY: fig08

# Experiment index (README.md, make list, the report's appendix); N = a seed.
fig08-elman-regression_ITEM := Figure 8
fig08-elman-regression_TARGET := fig08
fig08-elman-regression_IN := results/models/elman/static-seed-N-outputs.tsv
fig08-elman-regression_OUT := results/fig08-elman-regression.gp results/macros/fig08-elman-regression.tex figures/fig08-elman-regression.pdf figures/fig08-elman-regression-standalone.pdf
