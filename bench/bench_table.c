/* bench_table -- the table reader at scale: a 10-million-row, 4-column record
 * (pcsim's layout and number formats, about 420 MB of text) read by
 * pc_table_read, with the wall time, the peak resident memory of the reading
 * process against the 320 MB of values it holds, and a 1-million-row read to
 * show the time is linear in the size.  The files are written by a child
 * process into $TMPDIR (default /tmp) and removed afterwards. */
#define _POSIX_C_SOURCE 200809L
#include "bench_common.h"
#include "pc_err.h"
#include "pc_table.h"
#include <stdio.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

/* Write n rows "t u fc fc_noisy" as pcsim does, in a child process (so that
 * its memory is not the reader's); returns 0 on success. */
static int write_record(const char *path, size_t n)
{
    pid_t pid = fork();
    if (pid < 0) return -1;
    if (pid == 0) {
        FILE *fp = fopen(path, "w");
        if (!fp) _exit(1);
        pc_rng r;
        pc_rng_seed(&r, 2385);
        fprintf(fp, "# program: bench_table\n# t_s\tu_mm\tfc_N\tfc_noisy_N\n");
        for (size_t i = 0; i < n; i++) {
            double u = pc_rng_uniform_range(&r, -0.5, 0.5), f = 90.0 + 20.0 * pc_rng_gauss(&r);
            fprintf(fp, "%.6f\t%.9g\t%.10g\t%.10g\n", (double)i / 100.0, u, f, f + pc_rng_gauss(&r));
        }
        _exit(fclose(fp) == 0 ? 0 : 1);
    }
    int st;
    if (waitpid(pid, &st, 0) != pid || !WIFEXITED(st) || WEXITSTATUS(st) != 0) return -1;
    return 0;
}

/* Read `path`, returning the wall time, or a negative value on failure. */
static double timed_read(const char *path, size_t want_rows)
{
    pc_table t;
    char err[512];
    double t0 = bench_now();
    int rc = pc_table_read(path, &t, err, sizeof err);
    double dt = bench_now() - t0;
    if (rc != PC_OK) {
        fprintf(stderr, "bench_table: %s\n", err);
        return -1;
    }
    int ok = t.nrow == want_rows && t.ncol == 4 && t.names && strcmp(t.names[3], "fc_noisy_N") == 0;
    pc_table_free(&t);
    return ok ? dt : -1;
}

int main(void)
{
    const char *tmp = getenv("TMPDIR");
    char small[512], big[512];
    snprintf(small, sizeof small, "%s/bench-table-%ld-1M.tsv", tmp && *tmp ? tmp : "/tmp", (long)getpid());
    snprintf(big, sizeof big, "%s/bench-table-%ld-10M.tsv", tmp && *tmp ? tmp : "/tmp", (long)getpid());
    const size_t n_small = 1000000, n_big = 10000000;
    if (write_record(small, n_small) || write_record(big, n_big)) {
        fprintf(stderr, "bench_table: cannot write the records\n");
        unlink(small), unlink(big);
        return 1;
    }
    double ws = timed_read(small, n_small);
    double wb = timed_read(big, n_big);
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    unlink(small), unlink(big);
    if (ws < 0 || wb < 0) {
        fprintf(stderr, "bench_table: a read failed\n");
        return 1;
    }
    const double data_mib = (double)n_big * 4 * sizeof(double) / 1048576.0;
    const double rss_mib = (double)ru.ru_maxrss / 1024.0; /* ru_maxrss is in KiB */
    printf("bench table_read_1M_rows_wall %.2f s\n", ws);
    printf("bench table_read_10M_rows_wall %.2f s\n", wb);
    printf("bench table_read_10M_over_1M_time_ratio %.1f x\n", wb / ws);
    printf("bench table_read_10M_rows_peak_rss %.0f MiB\n", rss_mib);
    printf("bench table_read_10M_rows_rss_over_values %.2f x\n", rss_mib / data_mib);
    return 0;
}
