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
