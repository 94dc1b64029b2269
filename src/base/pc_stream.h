/* pc_stream.h -- the seed's sub-streams (pc_rng_seed_stream), one per
 * consumer, named once so that every program (the experiments, pcsim, pcfit)
 * draws the same numbers for the same seed. */
#ifndef PC_STREAM_H
#define PC_STREAM_H

/* Sub-streams of a seed (pc_rng_seed_stream), one per consumer, named once
 * here so that every program (the experiments, pcsim, pcfit) draws the same
 * numbers for the same seed: the record's irregularity and force noise, the
 * initial weights of each model, the input-ablation's replacement input, the
 * sample order of a shuffled NARX-R training, the phases of a track
 * irregularity (pc_track_synth), and the posterior draws of a response
 * estimate's variance share (pc_sysid.h). */
enum {
    PC_STREAM_IRREGULARITY = 1,
    PC_STREAM_NOISE = 2,
    PC_STREAM_NARX_INIT = 3,
    PC_STREAM_ELMAN_INIT = 4,
    PC_STREAM_BP_INIT = 5,
    PC_STREAM_ABLATION_INPUT = 6,
    PC_STREAM_NARX_ORDER = 7, /* NARX-R's sample order when it is shuffled */
    PC_STREAM_TRACK = 8,      /* the phases of an irregularity synthesised along the track */
    PC_STREAM_SHARE = 9       /* posterior draws of the variance share (pc_sysid.h); the
                                 estimators use 9, 10, 11 */
};

#endif
