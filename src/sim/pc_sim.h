/* pc_sim.h -- the pantograph-catenary simulator of the paper's section 2.2:
 * the catenary as an equivalent variable-stiffness spring k(t) (eq. 1) pressing on
 * a ternary (three lumped masses) pantograph (eqs. 2-4), integrated by fixed-step
 * classical RK4 with the irregularity u zero-order held over each output sample.
 * SI units throughout (m, s, kg, N); the command-line tools convert mm. */
#ifndef PC_SIM_H
#define PC_SIM_H

#include <stddef.h>
#include <stdio.h>
#include "pc_track.h"

/* Number of state variables: z1, z2, z3 (m) then z1', z2', z3' (m/s). */
#define PC_SIM_NSTATE 6

/* Every physical parameter of the model (the paper's section 4.1); defaults are the
 * paper's values (section 4.1). Displacements z are positive upwards. */
typedef struct {
    double v_kmh; /* train speed (km/h) */
    double L;     /* span length (m) */
    double L1;    /* dropper spacing (m) */
    double k0;    /* mean catenary stiffness (N/m) */
    double a1;    /* stiffness-difference coefficient of f1 (-) */
    double a2;    /* stiffness-difference coefficient of f2 (-) */
    double a3;    /* stiffness-difference coefficient of f1^2 (-) */
    double a4;    /* stiffness-difference coefficient of f3^2 (-) */
    double a5;    /* stiffness-difference coefficient of f4^2 (-) */
    double F;     /* static uplift force on the lower frame (N) */
    double m1;    /* pantograph head equivalent mass (kg) */
    double m2;    /* upper-frame equivalent mass (kg) */
    double m3;    /* lower-frame equivalent mass (kg) */
    double k1;    /* head stiffness, between m1 and m2 (N/m) */
    double k2;    /* upper-lower frame stiffness, between m2 and m3 (N/m) */
    double c1;    /* head damping, between m1 and m2 (N s/m) */
    double c2;    /* frame damping, between m2 and m3 (N s/m) */
    double c3;    /* damping between m3 and the car body (N s/m) */
} pc_sim_params;

/* Fill `p` with the paper's parameter values. */
void pc_sim_params_default(pc_sim_params *p);

/* Check that every parameter is physically possible (masses, stiffnesses,
 * lengths and the speed positive, dampers non-negative, all finite) and that
 * k(t) of eq. (1) stays positive for every t.  Returns 0 or PC_EINVAL and, on
 * failure, sets *why (if not NULL) to a static sentence naming the parameter. */
int pc_sim_params_check(const pc_sim_params *p, const char **why);

/* Equivalent catenary stiffness k(t) of eq. (1) in N/m at time t (s). */
double pc_sim_stiffness(const pc_sim_params *p, double t);

/* Smallest and largest value of k(t) over one full period of eq. (1) (the
 * stiffness is periodic in t with period 2 L / v when L/L1 is rational; the
 * routine samples 2 L / v finely), written to *kmin and *kmax. */
void pc_sim_stiffness_range(const pc_sim_params *p, double *kmin, double *kmax);

/* Time derivative dx of the state x under catenary stiffness k (N/m) and
 * irregularity u (m): eqs. (2)-(4) solved for the accelerations. */
void pc_sim_deriv(const pc_sim_params *p, double k, double u,
                  const double x[PC_SIM_NSTATE], double dx[PC_SIM_NSTATE]);

/* Static equilibrium under stiffness k and irregularity u: z1 = F/k - u,
 * z2 = z1 + F/k1, z3 = z2 + F/k2, zero velocities. */
void pc_sim_equilibrium(const pc_sim_params *p, double k, double u,
                        double x[PC_SIM_NSTATE]);

/* Contact force Fc = k * (z1 + u) in N (positive = the head presses on the
 * wire). */
double pc_sim_contact_force(double k, double u, const double x[PC_SIM_NSTATE]);

/* Simulate n output samples at `rate_hz`, sample i at t_i = i / rate_hz, with
 * the irregularity u_m[i] (m) held constant over [t_i, t_{i+1}) and `substeps`
 * RK4 steps per sample.  The initial state is the static equilibrium at k(0)
 * and u_m[0].  Writes the contact force at each sample time to fc[i] (N) and, if
 * `states` is not NULL, the state at t_i to states[i*6 .. i*6+5].  Returns 0,
 * PC_EINVAL for n == 0, substeps == 0, a non-positive rate or invalid
 * parameters, or PC_ENUMERIC if the state becomes non-finite. */
int pc_sim_run(const pc_sim_params *p, const double *u_m, size_t n,
               double rate_hz, unsigned substeps, double *fc, double *states);

/* ---- the general run: any start time, contact law and irregularity ---- */

/* Contact law at the head. */
typedef enum {
    PC_CONTACT_TWO_SIDED = 0, /* Fc = k(t) (z1 + u) whatever its sign: the paper's
                                 equivalent spring, which also pulls (default) */
    PC_CONTACT_ONE_SIDED = 1  /* Fc = max(0, k(t) (z1 + u)): the head leaves the wire
                                 when the force would be negative and flies free
                                 until it meets the wire again */
} pc_sim_contact;

/* What drives a general run besides the parameters.  The irregularity is
 * u(t) = u_m[i] over [t_i, t_{i+1}) (zero-order hold, the paper's form) plus
 * track(x0_m + v t) evaluated at every RK4 stage; either may be absent (then
 * it is zero).  Set every field: pc_sim_input_default gives the paper's
 * (t0 = 0, two-sided, no irregularity, static equilibrium start). */
typedef struct {
    double t0;               /* time of sample 0 (s); sample i is at t0 + i / rate.
                                k(t) and the track position use this absolute
                                time, so t0 sets the span phase of the record */
    pc_sim_contact contact;  /* contact law */
    const double *u_m;       /* n per-sample values (m), zero-order held, or NULL */
    const pc_track *track;   /* irregularity along the track (m over m), or NULL */
    double x0_m;             /* track position at t = 0 (m): x(t) = x0_m + v t */
    const double *x_init;    /* initial state (6 values) at t0, or NULL for the
                                static equilibrium at k(t0) and u(t0) */
} pc_sim_input;

/* What a general run reports besides the force. */
typedef struct {
    size_t n_loss; /* samples at which k(t)(z1 + u) < 0: the head is off the wire
                      (one-sided; the force written is 0) or the spring pulls it
                      (two-sided: a negative force) */
} pc_sim_info;

/* Fill *in with the paper's choices: t0 = 0, two-sided contact, no
 * irregularity, no track offset, the static-equilibrium start. */
void pc_sim_input_default(pc_sim_input *in);

/* Simulate n output samples at rate_hz, sample i at t_i = t0 + i / rate_hz,
 * with `substeps` RK4 steps per sample, the irregularity and contact law of
 * *in; writes the contact force at each sample time to fc[i] (N), the state
 * to states[6 i ..] if states is not NULL, and *info if info is not NULL.
 * With no track and two-sided contact this is the integrator of pc_sim_run,
 * operation for operation (t0 = 0, u_m and the equilibrium start give its
 * bits exactly); otherwise k and u are evaluated at every stage and the
 * contact law applied there.  With one-sided contact the right-hand side is
 * only Lipschitz at the switch, and fixed-step RK4 is then second order
 * (tests/test_sim_general.c measures it against an event-located
 * Dormand-Prince solve).  The deviation from any solution, the
 * response to u alone, is a run with F = 0 from x_init = 0 (the model is
 * affine in the state and u; RK4 preserves that exactly).  Returns 0;
 * PC_EINVAL as pc_sim_run, or for a non-finite t0 or x0, an unknown contact
 * law; PC_ESHORT when the track does not cover x(t) over [t_0, t_{n-1}];
 * PC_ENUMERIC for a non-finite state.  Allocates nothing. */
int pc_sim_run_ex(const pc_sim_params *p, const pc_sim_input *in, size_t n, double rate_hz,
                  unsigned substeps, double *fc, double *states, pc_sim_info *info);

/* The response to u alone, for the ground truth (pc_kernel.h).  Both check
 * only that the parameters are finite and the masses, lengths, speed and
 * rate positive (not pc_sim_params_check's stiffness scan, which costs more
 * than a one-sample run): call pc_sim_params_check once beforehand. */

/* The one-sample map of the deviation system (eqs. (2)-(4) with F = 0) as
 * pc_sim_run's RK4 computes it over [t0, t0 + 1/rate): the state after one
 * sample is Phi x + Gamma u for the state x at t0 and u (m) held over the
 * sample.  Phi (row-major 6 x 6) and Gamma (per m) are the runs of the
 * integrator from the unit states and from rest under u = 1, which is exact
 * because RK4 is linear in the state and u for this linear system.  Returns 0,
 * PC_EINVAL or PC_ENUMERIC.  Allocates nothing. */
int pc_sim_sample_map(const pc_sim_params *p, double t0, double rate_hz, unsigned substeps,
                      double Phi[36], double Gamma[6]);

/* The contact-force increment dfc[i] (N) that the zero-order-held u_m (m, n
 * samples; NULL = none) causes from rest at t0: the deviation system started
 * at 0, which is Fc(u) - Fc(0) for any two runs from the same state.  Samples
 * at t0 + i / rate_hz.  Returns 0, PC_EINVAL or PC_ENUMERIC.  Allocates
 * nothing. */
int pc_sim_deviation(const pc_sim_params *p, double t0, const double *u_m, size_t n,
                     double rate_hz, unsigned substeps, double *dfc);

/* The first convergent a / b of the continued fraction of r > 0 with
 * |a / b - r| <= rel_tol r and a, b <= max: returns 0 with *num = a and
 * *den = b, or PC_EINVAL when there is none (or r is not positive and finite). */
int pc_sim_rational(double r, double rel_tol, unsigned long max, unsigned long *num,
                    unsigned long *den);

/* Mean of k(t) of eq. (1) over time, k0 (1 + (a3 + a4 + a5) / 2) (N/m): f1
 * and f2 average to zero and f1^2, f3^2, f4^2 to one half. */
double pc_sim_mean_stiffness(const pc_sim_params *p);

/* The period of k(t) (s): lcm(L, L1) / v, with L / L1 recognised as a ratio
 * of integers a / b (b, a <= PC_SIM_RATIO_MAX, relative error 1e-9; then
 * lcm = b L = a L1).  Returns 0, or PC_EINVAL when L / L1 is no such ratio
 * (k(t) is then only quasi-periodic) or a parameter is not positive. */
int pc_sim_stiffness_period(const pc_sim_params *p, double *period_s);

/* Largest numerator or denominator pc_sim_stiffness_period tries for L / L1. */
#define PC_SIM_RATIO_MAX 10000

/* Undamped natural frequencies (Hz, ascending) of the pantograph with a
 * constant contact stiffness k at the head: the square roots of the
 * eigenvalues of M^-1 K over 2 pi, computed by symmetric Jacobi rotations. */
void pc_sim_natural_frequencies(const pc_sim_params *p, double k, double f_hz[3]);

/* One entry of the parameter table: lets tools set parameters by name (command
 * line, `name = value` files) and write them into provenance headers. */
typedef struct {
    const char *name;   /* parameter name as in the paper's section 4.1 ("k0", "m1", ...) */
    const char *unit;   /* SI unit, or "-" for dimensionless */
    const char *what;   /* one-line description */
    size_t offset;      /* byte offset of the field in pc_sim_params */
} pc_sim_param_info;

/* The table of all parameters, in the order of the report's parameter table, and its length. */
extern const pc_sim_param_info pc_sim_param_table[];
extern const size_t pc_sim_param_count;

/* Set the parameter called `name` to `value`.  Returns 0, or PC_EINVAL for an
 * unknown name (range checks are pc_sim_params_check's job). */
int pc_sim_param_set(pc_sim_params *p, const char *name, double value);

/* Value of parameter table entry `i`. */
double pc_sim_param_get(const pc_sim_params *p, size_t i);

/* Apply a parameter file to *p: '#' starts a comment, blank lines are
 * skipped, every other line is "NAME = VALUE" (blanks around both; NAME from
 * the parameter table, or speed_kmh for v; VALUE a finite decimal as
 * pc_parse_double takes it).  All or nothing: *p changes only if every line
 * is good (range checks stay pc_sim_params_check's).  Returns 0; PC_EIO
 * ("PATH: cannot open parameter file: REASON", or a read error), PC_EPARSE
 * ("PATH: line N: expected 'name = value'", "... 'V' is not a number", a NUL
 * byte), PC_EINVAL ("PATH: line N: unknown parameter 'NAME'") or PC_ENOMEM,
 * with that one line in err (errlen bytes). */
int pc_sim_params_read(const char *path, pc_sim_params *p, char *err, size_t errlen);

/* pc_sim_params_read from the open stream `fp` (not closed), `path` standing
 * for it in messages. */
int pc_sim_params_read_fp(FILE *fp, const char *path, pc_sim_params *p, char *err,
                          size_t errlen);

#endif
