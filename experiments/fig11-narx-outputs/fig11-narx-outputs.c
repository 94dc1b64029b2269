/* fig11-narx-outputs -- data of the paper's Figure 11: the series of target and output
 * for NARX-R, canonical seed, on the training and testing blocks (see pc_figdata.h).
 * usage: fig11-narx-outputs OUTPUTS.tsv SERIES.tsv MACROS.tex */
#include "tools/pc_figdata.h"

int main(int argc, char **argv)
{
    pc_cli_prog = "fig11-narx-outputs";
    pc_cli_blas_threads();
    return pc_figdata_series(argc, argv, "FigEleven");
}
