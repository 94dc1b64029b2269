/* fig09-narx-regression -- data of the paper's Figure 9: the regression of target and output
 * for NARX-R, canonical seed, on the training and testing blocks (see pc_figdata.h).
 * usage: fig09-narx-regression OUTPUTS.tsv FIT.gp MACROS.tex */
#include "pc_cli.h"
#include "pc_err.h"
#include "pc_io.h"
#include "pc_figdata.h"
#include <stdlib.h>
#include <stdio.h>

int main(int argc, char **argv)
{
    pc_cli_init("fig09-narx-regression");
    return pc_figdata_regression(argc, argv, "FigNine");
}
