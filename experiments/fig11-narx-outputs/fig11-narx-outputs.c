/* fig11-narx-outputs -- data of the paper's Figure 11: the series of target and output
 * for NARX-R, canonical seed, on the training and testing blocks (see pc_figdata.h).
 * usage: fig11-narx-outputs OUTPUTS.tsv SERIES.tsv MACROS.tex */
#include "pc_cli.h"
#include "pc_err.h"
#include "pc_io.h"
#include "pc_figdata.h"
#include <stdlib.h>
#include <stdio.h>

int main(int argc, char **argv)
{
    pc_cli_init("fig11-narx-outputs");
    return pc_figdata_series(argc, argv, "FigEleven");
}
