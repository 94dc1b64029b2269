/* pc_respfit.h -- the response estimators as a pcfit sub-command: `pcfit
 * --model fir|fir-ls|oe|auto` estimates the impulse response from an input
 * column to an output column of measured records (pc_sysid.h: the TC-
 * regularised FIR, the least squares, the output-error model and the BIC
 * choice between the last two), with a periodic part of the output removed,
 * and writes lag_s h lower upper with the variance share and the choice in
 * the summary.  `pcfit --model fir --help` lists the options. */
#ifndef PC_RESPFIT_H
#define PC_RESPFIT_H

/* 1 when the command line asks for a response model (its last --model is
 * fir, fir-ls, oe or auto), 0 otherwise. */
int pc_respfit_requested(int argc, char **argv);

/* Run the response estimators on the command line (argv[0] the program);
 * returns the exit status, and dies through pc_cli_die with one line on bad
 * input. */
int pc_respfit_main(int argc, char **argv);

#endif
