/* What the runner's files share: runner_main.c (command line, settings), runner_csv.c (two INS
 * CSVs), runner_log.c (a CAN capture), runner_transfer.c (an IMU CSV), runner_output.c (output
 * files under a temporary name, the estimate CSV and its summary, the state file). Host side. */
#ifndef TWINALIGN_RUNNER_H
#define TWINALIGN_RUNNER_H

#include <stdio.h>

#include "config_file.h"
#include "twinalign/transfer.h"
#include "twinalign/twinalign.h"

#define ARCSEC_PER_RAD 206264.80624709636
#define DEG_PER_RAD 57.29577951308232

extern const char *const prog;

/* What the command line asked for. */
typedef struct {
    const char *in1, *in2, *imu2, *out, *model, *config, *log, *out_log, *state_out, *state_in, *show_state;
    const char *guidance;  /* --guidance FILE: the guide's cycles */
    const char *sets[64];
    int nsets, lenient, quiet, print_config, rate_set;
    double rate; /* estimate rows per second, CSV mode */
} runner_opts;

/* The modes: each returns the exit status. */
int run_csv(const ta_settings *s, const runner_opts *o);
int run_log(const ta_settings *s, const runner_opts *o);

/* An output file written under a temporary name and renamed over its path only when the run
 * succeeded, so that a failed run leaves no partial output (and an old one intact). */
typedef struct {
    FILE *fp;
    const char *path;
    char tmp[4096];
} out_file;

/* The estimate CSV with more_columns after the common ones ("" or ",a,b"); stdout for "-";
 * NULL with a message if it cannot be written. */
FILE *open_estimate_with(out_file *o, const char *out, const char *more_columns);

/* Open path for writing under a temporary name beside it (stdout for "-"); NULL if it cannot. */
FILE *out_open(out_file *o, const char *path);

/* Close; keep it (rename) when ok, else remove it. Returns 0, or 1 with a message. */
int out_close(out_file *o, int ok);

/* Nonzero, with a message, if output out (what) is the same file as input in (in_what). */
int same_file(const char *out, const char *what, const char *in, const char *in_what);

/* The estimate CSV with the common columns only. */
FILE *open_estimate(out_file *o, const char *out);

/* One estimate row, with its line's end. */
void write_row(FILE *fp, const ta_estimate *e);

/* The guidance columns (docs/conventions.md) after the common ones, and a row with them. */
#define GUIDE_COLUMNS ",next_manoeuvre,eta_dtheta_s,eta_dgamma_s,eta_dpsi_s"
void write_guided_row(FILE *fp, const ta_estimate *e, const ta_guide *g);

/* --guidance FILE: a row per guide cycle (the manoeuvre asked, each quantity's best, the
 * predicted times and the gains each manoeuvre was predicted to bring). */
typedef struct {
    out_file of;
    FILE *fp;
    uint32_t cycles;
} guide_trace;
int guide_trace_open(guide_trace *t, const char *path);   /* 0, or 1 with a message */
void guide_trace_row(guide_trace *t, int64_t t_us, const ta_guide *g); /* if a cycle ended */
int guide_trace_close(guide_trace *t, int ok);
/* The summary's guidance line. */
void print_guidance(const ta_guide *g, const ta_estimate *e);

/* The summary's last lines: model, health, the three angles, time offset and lever arm. */
void print_consistency(const ta_estimate *e);
void print_estimate(const ta_settings *s, const ta_estimate *est);
void print_changes(const ta_filter *f, const ta_estimate *e);
void print_changes_transfer(const ta_tx *f, const ta_estimate *e);
int show_state(const char *path);

/* Nonzero, with a message, if the final estimate is not healthy (the run then exits 1). */
int final_unhealthy(const ta_estimate *est);

/* The dual-INS calibration to path (NULL: nothing). Returns 0, or 1 with a message. */
int save_final(const ta_filter *f, const char *path);
int resume_state(ta_filter *f, const char *path);
int resume_state_transfer(ta_tx *f, const char *path);

/* The common columns of an estimate row, without the line's end. */
void write_fields(FILE *fp, const ta_estimate *e);

/* Transfer alignment's estimate CSV: the common columns, then the slave's biases and sigmas
 * (TRANSFER_COLUMNS); its estimate with the counters filled; the summary lines. */
extern const char *const TRANSFER_COLUMNS;
void transfer_estimate(const ta_tx *f, ta_estimate *e);
void write_transfer_row(FILE *fo, const ta_tx *f);
void print_transfer_counts(const ta_tx *f);
void print_transfer_estimate(const ta_tx *f, const ta_settings *s);

/* Transfer alignment from an INS1 CSV and an IMU CSV: rows every 1/rate s of INS1 time (0:
 * every fused record); the calibration saved to state_out (NULL: not) when the run succeeds.
 * Returns the exit status. */
int run_transfer(const ta_settings *s, const char *ins1, const char *imu2, const char *out,
                 const char *state_out, const char *state_in, double rate, int quiet);

/* The transfer calibration to path (NULL: nothing). Returns 0, or 1 with a message. */
int save_final_transfer(const ta_tx *f, const char *path);

#endif
