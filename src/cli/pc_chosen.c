/* pc_chosen.c -- reading select-hyperparameters' chosen file (see pc_chosen.h). */
#include "pc_chosen.h"
#include "pc_cli.h"

void pc_chosen_narx(const char *path, size_t epochs, pc_sgdreg_param *sp, double *init_a)
{
    pc_sgdreg_param_default(sp);
    sp->gamma = pc_cli_kv(path, "narx_gamma");
    sp->eta = pc_cli_kv(path, "narx_eta");
    sp->epochs = epochs;
    *init_a = pc_cli_kv(path, "narx_init_a");
    if (!(sp->gamma >= 0 && sp->gamma <= 1)) pc_cli_die("%s: narx_gamma must lie in [0, 1]", path);
    if (!(sp->eta > 0)) pc_cli_die("%s: narx_eta must be positive", path);
    if (!(*init_a >= 0)) pc_cli_die("%s: narx_init_a must not be negative", path);
}

void pc_chosen_bp(const char *path, size_t max_window, size_t *window, size_t *hidden)
{
    double r = pc_cli_kv(path, "bp_window"), h = pc_cli_kv(path, "bp_hidden");
    if (!(r >= 0 && r <= (double)max_window && r == (double)(size_t)r))
        pc_cli_die("%s: bp_window must be an integer in 0..%zu", path, max_window);
    if (!(h >= 1 && h <= 1000 && h == (double)(size_t)h))
        pc_cli_die("%s: bp_hidden must be an integer in 1..1000", path);
    *window = (size_t)r;
    *hidden = (size_t)h;
}
