# Beyond the paper: an irregularity along the track at 150, 250 and 350 km/h
# against the prediction from the time-invariant response and the spectrum,
# and the rate dependence of the paper's per-sample draw.
IRS := irregularity-speed
IRS_OUT := results/$(IRS).tsv results/$(IRS)-sample.tsv results/$(IRS)-spectrum.tsv
$(call exp_out,$(IRS),$(IRS_OUT) results/macros/$(IRS).tex) &: $(B)/exp/$(IRS) | results
	$(call msg,RUN,$(IRS))
	$(Q)mkdir -p results/macros
	$(Q)$(call timed,$(IRS)) $(B)/exp/$(IRS) results/$(IRS) results/macros/$(IRS).tex
$(IRS)_DATA := $(IRS_OUT)
MACROS += results/macros/$(IRS).tex
speed: figures/$(IRS).pdf figures/$(IRS)-standalone.pdf results/macros/$(IRS).tex
.PHONY: speed

# Experiment index (README.md, make list, the report's appendix).
irregularity-speed_ITEM := beyond the paper (an irregularity along the track)
irregularity-speed_TARGET := speed
# The program's only input is the library: the modules it rests on.
irregularity-speed_IN += src/sim/pc_track.c src/sim/pc_lti.c
