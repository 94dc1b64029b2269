/* pc_chosen.h -- the settings that experiments/select-hyperparameters chooses
 * on the training block (its "chosen" file of key = value lines), read and
 * range-checked in one place for every program that trains with them. */
#ifndef PC_CHOSEN_H
#define PC_CHOSEN_H

#include <stddef.h>
#include "pc_sgdreg.h"

/* NARX-R: narx_gamma, narx_eta and narx_init_a (0 = Nguyen-Widrow, a > 0 =
 * uniform on [-a, a]) from `path`, with `epochs` epochs in time order; dies
 * naming the file and the key on a missing or out-of-range value. */
void pc_chosen_narx(const char *path, size_t epochs, pc_sgdreg_param *sp, double *init_a);

/* BP: bp_window (an integer in 0..max_window) and bp_hidden (1..1000). */
void pc_chosen_bp(const char *path, size_t max_window, size_t *window, size_t *hidden);

#endif
