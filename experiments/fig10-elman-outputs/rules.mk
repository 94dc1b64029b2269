# Figure 10: series of Elman-LM (static Jacobian), canonical seed (no retraining: reads the training
# experiment's outputs file).
results/fig10-elman-outputs.tsv results/macros/fig10-elman-outputs.tex &: $(B)/exp/fig10-elman-outputs $(ELMAN_DIR)/static-seed-$(CANONICAL_SEED)-outputs.tsv
	$(call msg,RUN,fig10-elman-outputs)
	$(Q)mkdir -p results/macros
	$(Q)$(call timed,fig10-elman-outputs) $(B)/exp/fig10-elman-outputs $(ELMAN_DIR)/static-seed-$(CANONICAL_SEED)-outputs.tsv results/fig10-elman-outputs.tsv results/macros/fig10-elman-outputs.tex
fig10-elman-outputs_DATA := results/fig10-elman-outputs.tsv $(ELMAN_DIR)/static-seed-$(CANONICAL_SEED)-outputs.tsv
MACROS += results/macros/fig10-elman-outputs.tex
fig10: figures/fig10-elman-outputs.pdf figures/fig10-elman-outputs-standalone.pdf
.PHONY: fig10

# Experiment index (README.md, make list, the report's appendix); N = a seed.
fig10-elman-outputs_ITEM := Figure 10
fig10-elman-outputs_TARGET := fig10
fig10-elman-outputs_IN := results/models/elman/static-seed-N-outputs.tsv
fig10-elman-outputs_OUT := results/fig10-elman-outputs.tsv results/macros/fig10-elman-outputs.tex figures/fig10-elman-outputs.pdf figures/fig10-elman-outputs-standalone.pdf
