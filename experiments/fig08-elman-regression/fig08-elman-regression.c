/* fig08-elman-regression -- data of the paper's Figure 8: the regression of target and output
 * for Elman-LM (static Jacobian), canonical seed, on the training and testing blocks (see pc_figdata.h).
 * usage: fig08-elman-regression [--calibrated] OUTPUTS.tsv FIT.gp MACROS.tex
 * --calibrated: the same data of a calibrated run (the figure's companion in the
 * calibrated reading), its macros named FigEightCal... instead of FigEight... */
#include "pc_cli.h"
#include "pc_err.h"
#include "pc_io.h"
#include "pc_figdata.h"
#include <stdlib.h>
#include <stdio.h>
#include <string.h>

int main(int argc, char **argv)
{
    pc_cli_init("fig08-elman-regression");
    if (argc > 1 && !strcmp(argv[1], "--calibrated")) {
        argv[1] = argv[0];
        return pc_figdata_regression(argc - 1, argv + 1, "FigEightCal");
    }
    return pc_figdata_regression(argc, argv, "FigEight");
}
