/* pc_paper.h -- the settings of Zhang, Qin, Cheng, Jia and Xing (TRB 2013)
 * that the package's programs share, named once: pcfit's RECORD mode and every
 * experiment read them from here, so that a change of reading is made in one
 * place.  Two kinds of value:
 *   - the paper's own (section and equation given beside each);
 *   - the package's readings where the paper is silent (the readings table of
 *     the report, Table 4), marked "reading".
 * Header only: constants, no code.  The protocol's split and validation tail
 * are in pc_protocol.h (which uses these), the seed's sub-streams in
 * pc_stream.h, the activation's steepness (lambda = 2, tansig) in pc_nn.h. */
#ifndef PC_PAPER_H
#define PC_PAPER_H

/* ---- data (section 4.1) ---- */

/* Samples per record: 20 s at 100 Hz. */
#define PC_PAPER_NSAMPLES 2000

/* Sampling rate of the records (Hz). */
#define PC_PAPER_RATE_HZ 100.0

/* Samples 1..1300 train, 1301..2000 test: the training block's share of a
 * record, floor(0.65 n) samples (1300 of 2000). */
#define PC_PAPER_NTRAIN 1300
#define PC_PAPER_TRAIN_FRACTION 0.65

/* ---- NARX-R (section 3, eqs. 5-12; section 4.2) ---- */

/* Input taps u(t)..u(t-R) and fed-back outputs y(t-1)..y(t-Q) (eq. 5). */
#define PC_PAPER_NARX_R 45
#define PC_PAPER_NARX_Q 45

/* Hidden nodes of NARX-R. */
#define PC_PAPER_NARX_HIDDEN 17

/* Training epochs of NARX-R (its Fig. 7 shows 500 iterations). */
#define PC_PAPER_NARX_EPOCHS 500

/* The first target of the paper's protocol, 0-based: the delay lines need
 * max(R, Q) = 45 samples of history, so targets are samples 46..N. */
#define PC_PAPER_FIRST_TARGET 45

/* ---- Elman-LM (section 4.2) ---- */

/* Hidden nodes and Levenberg-Marquardt epochs (its Fig. 6: 300 iterations). */
#define PC_PAPER_ELMAN_HIDDEN 20
#define PC_PAPER_ELMAN_EPOCHS 300

/* ---- BP (section 4.2; input and size are readings) ---- */

/* Reading: one tansig hidden layer of 10 nodes (MATLAB's default), on the
 * NARX-R input window u(t)..u(t-45) without feedback. */
#define PC_PAPER_BP_HIDDEN 10

/* Reading: trainlm's default epoch limit, with its early stopping after 6
 * validation failures (max_fail). */
#define PC_PAPER_BP_EPOCHS 1000
#define PC_PAPER_BP_MAX_FAIL 6

#endif
