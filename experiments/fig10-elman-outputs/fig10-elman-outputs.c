/* fig10-elman-outputs -- data of the paper's Figure 10: the series of target and output
 * for Elman-LM (static Jacobian), canonical seed, on the training and testing blocks (see pc_figdata.h).
 * usage: fig10-elman-outputs OUTPUTS.tsv SERIES.tsv MACROS.tex */
#include "tools/pc_figdata.h"

int main(int argc, char **argv)
{
    pc_cli_prog = "fig10-elman-outputs";
    pc_cli_blas_threads();
    return pc_figdata_series(argc, argv, "FigTen");
}
