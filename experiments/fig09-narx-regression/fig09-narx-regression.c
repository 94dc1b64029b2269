/* fig09-narx-regression -- data of the paper's Figure 9: the regression of target and output
 * for NARX-R, canonical seed, on the training and testing blocks (see pc_figdata.h).
 * usage: fig09-narx-regression OUTPUTS.tsv FIT.gp MACROS.tex */
#include "tools/pc_figdata.h"

int main(int argc, char **argv)
{
    pc_cli_prog = "fig09-narx-regression";
    pc_cli_blas_threads();
    return pc_figdata_regression(argc, argv, "FigNine");
}
