/* pc_figdata.h -- the data behind the paper's regression figures (8, 9) and
 * output-series figures (10, 11), derived from a model's outputs file (columns
 * sample, block, target, output[, ...]) written by a training experiment, so
 * that each figure's experiment program is one call and never retrains. */
#ifndef PC_FIGDATA_H
#define PC_FIGDATA_H

/* Regression figure: the least-squares line output = a T + b and R for the
 * training (block 0) and testing (block 1) targets, written as gnuplot
 * variables (FIT.gp: train_a, train_b, train_r, train_n, test_...) and report
 * macros (MACROS.tex: PREFIX{Train,Test}{A,B,R,N}).
 * argv: PROG OUTPUTS.tsv FIT.gp MACROS.tex.  Returns 0 or dies. */
int pc_figdata_regression(int argc, char **argv, const char *prefix);

/* Output-series figure: target and output with each row's position within its
 * block and its sample number in the record (columns block, index, sample,
 * target, output), and the
 * root-mean-square residual per block as report macros
 * (PREFIX{Train,Test}{N,ResidRms}).
 * argv: PROG OUTPUTS.tsv SERIES.tsv MACROS.tex.  Returns 0 or dies. */
int pc_figdata_series(int argc, char **argv, const char *prefix);

#endif
