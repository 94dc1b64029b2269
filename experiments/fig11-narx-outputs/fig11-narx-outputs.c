/* fig11-narx-outputs -- data of the paper's Figure 11: the series of target and output
 * for NARX-R, canonical seed, on the training and testing blocks (see pc_figdata.h).
 * usage: fig11-narx-outputs [--calibrated] OUTPUTS.tsv SERIES.tsv MACROS.tex
 * --calibrated: the same data of a calibrated run (the figure's companion in the
 * calibrated reading), its macros named FigElevenCal... instead of FigEleven... */
#include "pc_cli.h"
#include "pc_err.h"
#include "pc_io.h"
#include "pc_figdata.h"
#include <stdlib.h>
#include <stdio.h>
#include <string.h>

int main(int argc, char **argv)
{
    pc_cli_init("fig11-narx-outputs");
    if (argc > 1 && !strcmp(argv[1], "--calibrated")) {
        argv[1] = argv[0];
        return pc_figdata_series(argc - 1, argv + 1, "FigElevenCal");
    }
    return pc_figdata_series(argc, argv, "FigEleven");
}
