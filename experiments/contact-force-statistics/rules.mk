# Beyond the paper: EN 50317 / EN 50318 contact-force statistics of the
# paper's model at four speeds, two contact laws and three irregularities,
# beside the reference ranges of reference-ranges.tsv.
CFS := contact-force-statistics
CFS_REF := experiments/$(CFS)/reference-ranges.tsv
$(call exp_out,$(CFS),results/$(CFS).tsv results/$(CFS)-figure.tsv results/$(CFS)-table.tex results/macros/$(CFS).tex) &: $(B)/exp/$(CFS) $(call exp_in,$(CFS),$(CFS_REF)) | results
	$(call msg,RUN,$(CFS))
	$(Q)mkdir -p results/macros
	$(Q)$(call timed,$(CFS)) $(B)/exp/$(CFS) $(CFS_REF) results/$(CFS).tsv results/$(CFS)-table.tex results/macros/$(CFS).tex
$(CFS)_DATA := results/$(CFS)-figure.tsv $(CFS_REF)
MACROS += results/macros/$(CFS).tex
TABLES += results/$(CFS)-table.tex
stats: figures/$(CFS).pdf figures/$(CFS)-standalone.pdf results/macros/$(CFS).tex results/$(CFS)-table.tex
.PHONY: stats

# Experiment index (README.md, make list, the report's appendix).
contact-force-statistics_ITEM := beyond the paper (EN 50318 contact-force statistics)
contact-force-statistics_TARGET := stats
