/*
 * The runner's CSV mode: the rows of both INS CSVs go through the core's pairing
 * (twinalign/pair.h), the code the bus layer pairs CAN epochs with: INS2 used as is when the
 * tags coincide (within 1 us), interpolated between its neighbours otherwise, never across more
 * than bus.pair_max_span_ms.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ins_csv.h"
#include "runner.h"
#include "twinalign/guide.h"
#include "twinalign/pair.h"

typedef struct {
    ta_filter f;
    ta_guide guide;
    ta_pair pair;
    ta_csv_reader r1, r2;
    int eof2, have2;
    int64_t last2_t;       /* time tag of the newest INS2 row pushed */
    FILE *fo;
    guide_trace trace;
    int64_t period_us, next_out;
    int have_out;
    unsigned long n1, rejected, gaps;
} csv_run;

/* Push INS2 rows into the pairing until one is at or after t (or INS2 ends). */
static int feed_ins2(csv_run *r, int64_t t)
{
    while (!r->eof2 && (!r->have2 || r->last2_t < t)) {
        ta_timed_sample e;
        const int rc = ta_csv_next(&r->r2, &e.t_us, &e.s);
        if (rc < 0) {
            fprintf(stderr, "%s: %s\n", prog, r->r2.err);
            return -1;
        }
        if (rc == 0) {
            r->eof2 = 1;
            break;
        }
        (void)ta_pair_push(&r->pair, 1, &e);
        r->have2 = 1;
        r->last2_t = e.t_us;
    }
    return 0;
}

/* Step the filter with every paired epoch; a row every period (the first one too). */
static void step_pairs(csv_run *r)
{
    ta_epoch e;
    while (ta_pair_next(&r->pair, &e) > 0) {
        ta_status st;
        e.has_specific_force = 0;
        st = ta_step(&r->f, &e);
        if (st < 0) {
            ++r->rejected;
            continue;
        }
        r->gaps += st == TA_GAP;
        (void)ta_guide_step(&r->guide, &r->f, &e);
        guide_trace_row(&r->trace, e.t_us, &r->guide);
        if (!r->have_out || r->period_us == 0 || e.t_us >= r->next_out) {
            ta_estimate est;
            ta_get_estimate(&r->f, &est);
            write_guided_row(r->fo, &est, &r->guide);
            r->next_out = (r->have_out ? r->next_out : e.t_us) + r->period_us;
            if (r->period_us > 0 && r->next_out <= e.t_us) { /* after a gap: the next due time */
                r->next_out += ((e.t_us - r->next_out) / r->period_us + 1) * r->period_us;
            }
            r->have_out = 1;
        }
    }
}

static void print_csv_summary(const csv_run *r, const ta_settings *s, const ta_estimate *est)
{
    const ta_pair_counters *c = ta_pair_counts(&r->pair);
    printf("epochs: %lu INS1, %lu paired (%lu exact, %lu interpolated), %lu unpaired, "
           "%lu rejected, %lu gaps, %lu updates gated\n",
           r->n1, (unsigned long)c->paired, (unsigned long)(c->paired - c->interpolated),
           (unsigned long)c->interpolated, (unsigned long)c->unpaired, r->rejected, r->gaps,
           (unsigned long)est->count.gated);
    print_estimate(s, est);
    print_changes(&r->f, est);
    print_guidance(&r->guide, est);
}

/* Every INS1 row, with INS2 fed ahead of it, through the pairing and the filter. Returns 0, or
 * an exit status. */
static int feed_csv(csv_run *r)
{
    for (;;) {
        ta_timed_sample e1;
        const int rc = ta_csv_next(&r->r1, &e1.t_us, &e1.s);
        if (rc < 0) {
            fprintf(stderr, "%s: %s\n", prog, r->r1.err);
            return 1;
        }
        if (rc == 0) {
            break;
        }
        ++r->n1;
        if (feed_ins2(r, e1.t_us + ta_pair_shift(&r->pair)) != 0) { /* INS2 data of t */
            return 1;
        }
        (void)ta_pair_push(&r->pair, 0, &e1);
        step_pairs(r);
    }
    ta_pair_flush(&r->pair);
    return 0;
}

int run_csv(const ta_settings *s, const runner_opts *o)
{
    static csv_run r;
    out_file est_out;
    ta_estimate est;
    int rc;
    memset(&r, 0, sizeof r);
    if (ta_init(&r.f, &s->filter) != TA_OK || ta_guide_init(&r.guide, &s->guide) != TA_OK ||
        ta_pair_init(&r.pair, s->bus.pair_max_span_us) != TA_OK ||
        ta_pair_time_config(&r.pair, &s->filter) != TA_OK) {
        fprintf(stderr, "%s: invalid configuration\n", prog);
        return 2;
    }
    if (resume_state(&r.f, o->state_in) != 0) {
        return 1;
    }
    if (o->state_in != NULL) {  /* the offset resumed is relative to the shift it was paired with */
        (void)ta_pair_set_shift(&r.pair, ta_time_shift(&r.f));
    }
    if (ta_csv_open(&r.r1, o->in1) != 0) {
        fprintf(stderr, "%s: %s\n", prog, r.r1.err);
        return 1;
    }
    if (ta_csv_open(&r.r2, o->in2) != 0) {
        fprintf(stderr, "%s: %s\n", prog, r.r2.err);
        ta_csv_close(&r.r1);
        return 1;
    }
    if ((r.fo = open_estimate_with(&est_out, o->out, GUIDE_COLUMNS)) == NULL) {
        return 1;
    }
    if (guide_trace_open(&r.trace, o->guidance) != 0) {
        (void)out_close(&est_out, 0);
        return 1;
    }
    r.period_us = o->rate > 0 ? (int64_t)llround(1e6 / o->rate) : 0;
    rc = feed_csv(&r);
    ta_csv_close(&r.r1);
    ta_csv_close(&r.r2);
    ta_get_estimate(&r.f, &est);
    if (rc == 0 && r.have_out && est.t_us != 0 && r.period_us > 0 &&
        r.next_out - r.period_us != est.t_us) {
        write_guided_row(r.fo, &est, &r.guide);   /* the final estimate always ends the file */
    }
    if (rc == 0 && ta_pair_counts(&r.pair)->paired == 0) {
        fprintf(stderr, "%s: no INS1 epoch has an INS2 epoch at or around its time: "
                "different time bases?\n", prog);
        rc = 1;
    }
    if (rc == 0 && !o->quiet) {
        print_csv_summary(&r, s, &est);
    }
    if (rc == 0 && est.count.used == 0) {
        fprintf(stderr, "%s: no epoch accepted: all %lu paired epochs were rejected (out of "
                "range, not finite or out of time order)\n", prog,
                (unsigned long)ta_pair_counts(&r.pair)->paired);
        rc = 1;
    }
    if (rc == 0 && final_unhealthy(&est)) {
        rc = 1;
    }
    if (rc == 0) {
        rc = save_final(&r.f, o->state_out);
    }
    if (out_close(&est_out, rc == 0) != 0) {
        rc = 1;
    }
    if (guide_trace_close(&r.trace, rc == 0) != 0) {
        rc = 1;
    }
    return rc;
}
