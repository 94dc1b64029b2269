/* fig08-elman-regression -- data of the paper's Figure 8: the regression of target and output
 * for Elman-LM (static Jacobian), canonical seed, on the training and testing blocks (see pc_figdata.h).
 * usage: fig08-elman-regression OUTPUTS.tsv FIT.gp MACROS.tex */
#include "pc_cli.h"
#include "pc_err.h"
#include "pc_io.h"
#include "pc_figdata.h"
#include <stdlib.h>
#include <stdio.h>

int main(int argc, char **argv)
{
    pc_cli_init("fig08-elman-regression");
    return pc_figdata_regression(argc, argv, "FigEight");
}
