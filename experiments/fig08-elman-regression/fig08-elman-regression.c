/* fig08-elman-regression -- data of the paper's Figure 8: the regression of target and output
 * for Elman-LM (static Jacobian), canonical seed, on the training and testing blocks (see pc_figdata.h).
 * usage: fig08-elman-regression OUTPUTS.tsv FIT.gp MACROS.tex */
#include "tools/pc_figdata.h"

int main(int argc, char **argv)
{
    pc_cli_prog = "fig08-elman-regression";
    pc_cli_blas_threads();
    return pc_figdata_regression(argc, argv, "FigEight");
}
