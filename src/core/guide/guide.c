/*
 * The guide (twinalign/guide.h): its cycle over the candidate manoeuvres, the choice, and the
 * recent motion's information rates the predicted times come from.
 */
#include <string.h>

#include "guide/guide_internal.h"
#include "filter/filter_internal.h"
#include "math/numeric.h"
#include "math/ud.h"

/* A manoeuvre is asked only when it brings clearly more than driving on: this much more of
 * the missing information, plus a floor (a few per cent of one quantity's way). */
#define CLEARLY_MORE TA_R(1.2)
#define CLEARLY_FLOOR TA_R(0.03)
#define RATE_WINDOW_S TA_R(60)     /* the recent motion's span */
#define SETTLE_S 10                /* the rates' average starts this long after the start */

static const char *const names[] = {"none", "turn", "accelerate", "climb", "roll", "drive"};

const char *ta_manoeuvre_name(uint32_t m)
{
    return m <= TA_MAN_DRIVE ? names[m] : "?";
}

void ta_guide_config_default(ta_guide_config *cfg)
{
    if (cfg == NULL) {
        return;
    }
    cfg->period_s = 5;
    cfg->horizon_s = 20;
    cfg->step_s = 1;
    cfg->speed_mps = 10;
    cfg->turn_rate_dps = 10;
    cfg->max_accel_mps2 = 3;
    cfg->accel_mps2 = TA_R(1.5);
    cfg->hill_pitch_deg = 5;
    cfg->roll_deg = 2;
    cfg->roll_period_s = 4;
    cfg->eta_max_s = 3600;
    cfg->manoeuvres = (1u << TA_MAN_TURN) | (1u << TA_MAN_ACCELERATE) | (1u << TA_MAN_CLIMB);
}

static int in(ta_real v, ta_real lo, ta_real hi)
{
    return v >= lo && v <= hi;   /* false for NaN */
}

static void no_guidance(ta_guidance *o)
{
    int q;
    memset(o, 0, sizeof *o);
    o->next = TA_MAN_DRIVE;
    for (q = 0; q < TA_GUIDE_QUANTITIES; ++q) {
        o->eta_s[q] = -1;
        o->eta_asked_s[q] = -1;
        o->best[q] = TA_MAN_DRIVE;
    }
    for (q = 0; q < TA_GUIDE_BIASES; ++q) {
        o->best_bias[q] = TA_MAN_DRIVE;
    }
}

ta_status ta_guide_init(ta_guide *g, const ta_guide_config *cfg)
{
    if (g == NULL || cfg == NULL) {
        return TA_ERR_ARG;
    }
    if (!in(cfg->period_s, 1, 600) || !in(cfg->horizon_s, 2, 120) ||
        !in(cfg->step_s, TA_R(0.1), 10) || cfg->step_s > cfg->horizon_s / 2 ||
        !in(cfg->speed_mps, 0, 300) || !in(cfg->turn_rate_dps, 0, 90) || !(cfg->turn_rate_dps > 0) ||
        !in(cfg->max_accel_mps2, 0, 50) || !(cfg->max_accel_mps2 > 0) ||
        !in(cfg->accel_mps2, 0, 50) || !(cfg->accel_mps2 > 0) ||
        !in(cfg->hill_pitch_deg, 0, 45) || !(cfg->hill_pitch_deg > 0) ||
        !in(cfg->roll_deg, 0, 60) || !(cfg->roll_deg > 0) || !in(cfg->roll_period_s, 1, 60) ||
        !in(cfg->eta_max_s, 60, TA_R(1e6)) ||
        (cfg->manoeuvres & ~((1u << TA_MAN_TURN) | (1u << TA_MAN_ACCELERATE) |
                             (1u << TA_MAN_CLIMB) | (1u << TA_MAN_ROLL) | (1u << TA_MAN_DRIVE))) != 0) {
        return TA_ERR_ARG;
    }
    memset(g, 0, sizeof *g);
    g->cfg = *cfg;
    g->cfg.manoeuvres |= 1u << TA_MAN_DRIVE;
    g->steps = (int)(cfg->horizon_s / cfg->step_s + TA_R(0.5));
    no_guidance(&g->out);
    return TA_OK;
}

static int flagged(uint32_t flags, int q);

ta_status ta_guide_get(const ta_guide *g, uint32_t flags, ta_guidance *out)
{
    int q, all = 1;
    if (g == NULL || out == NULL) {
        return TA_ERR_ARG;
    }
    *out = g->out;
    if (flags == 0 || !g->have_tick) {
        return TA_OK;
    }
    for (q = 0; q < TA_GUIDE_QUANTITIES; ++q) {
        if (!g->sigma_estimated[q]) {
            continue;
        }
        if (flagged(flags, q)) {
            out->eta_s[q] = 0;
            out->eta_asked_s[q] = 0;
            out->best[q] = TA_MAN_NONE;
        } else {
            all = 0;
            if (out->eta_s[q] == 0) {
                out->eta_s[q] = g->window_s;
            }
        }
    }
    if (all) {
        out->next = TA_MAN_NONE;
    } else if (out->next == TA_MAN_NONE) {
        out->next = TA_MAN_DRIVE;
    }
    return TA_OK;
}

/* Quantity q: its state, whether f estimates it, its converged sigma and flag. */
static int state_of(int q)
{
    return q < 3 ? TA_X_MU_THETA + q : (q == 3 ? TA_X_DT : TA_X_LEV_X + q - 4);
}

static int estimated(const ta_filter *f, int q)
{
    return q < 3 || (q == 3 ? f->cfg.time_offset_sigma_ms > 0 : f->cfg.lever_sigma_m > 0);
}

static ta_real converged_sigma(const ta_filter *f, int q)
{
    return q < 3 ? f->cfg.converged_sigma_arcsec * TA_ARCSEC
                 : (q == 3 ? f->cfg.converged_time_offset_ms * TA_R(1e-3) : f->cfg.converged_lever_m);
}

static int flagged(uint32_t flags, int q)
{
    static const uint32_t bit[TA_GUIDE_QUANTITIES] = {
        TA_FLAG_CONV_THETA, TA_FLAG_CONV_GAMMA, TA_FLAG_CONV_PSI, TA_FLAG_CONV_TIME,
        TA_FLAG_CONV_LEVER, TA_FLAG_CONV_LEVER, TA_FLAG_CONV_LEVER};
    return (flags & bit[q]) != 0;
}

/* Once a second of epoch time: the sigmas, their information's rate over the recent motion
 * (an average over about RATE_WINDOW_S, unbiased at its start), the predicted times. The
 * average starts SETTLE_S after the calibration did, or after a quantity was re-opened (its
 * information fell tenfold): what the first seconds bring is the prior collapsing onto the
 * first attitude difference, a rate no motion sustains. */
static void tick(ta_guide *g, const ta_filter *f, int64_t t_us, ta_real span)
{
    ta_estimate est;
    ta_real a;
    int q, settled;
    ta_get_estimate(f, &est);
    g->flags = est.flags;
    g->window_s = f->cfg.consistency_window_s;
    for (q = 0; q < TA_GUIDE_QUANTITIES; ++q) {
        g->sigma[q] = q < 3 ? est.sigma[q] : (q == 3 ? est.sigma_time_offset : est.sigma_lever[q - 4]);
        if (g->have_tick && g->sigma[q] > 0 && g->info[q] > 0 &&
            10 * g->sigma[q] * g->sigma[q] * g->info[q] < 1 && estimated(f, q)) {
            g->t_start_us = t_us;          /* re-opened: the average anew */
        }
    }
    if (!g->have_tick) {
        g->t_start_us = t_us;
    }
    settled = t_us - g->t_start_us >= (int64_t)SETTLE_S * 1000000;
    if (!settled) {
        g->rate_weight = 0;
        memset(g->info_rate, 0, sizeof g->info_rate);
    }
    a = span / RATE_WINDOW_S;
    a = a > 1 ? 1 : a;
    if (g->have_tick && settled) {
        g->rate_weight += a * (1 - g->rate_weight);
    }
    for (q = 0; q < TA_GUIDE_QUANTITIES; ++q) {
        const ta_real s = g->sigma[q], sc = converged_sigma(f, q);
        const ta_real y = s > 0 ? 1 / (s * s) : 0;
        ta_real eta = -1;
        if (g->have_tick && settled) {
            g->info_rate[q] += a * ((y - g->info[q]) / span - g->info_rate[q]);
        }
        g->info[q] = y;
        g->sigma_estimated[q] = (uint8_t)(estimated(f, q) ? 1 : 0);
        if (!estimated(f, q) || flagged(est.flags, q)) {
            eta = 0;
        } else if (s < sc) {
            eta = f->cfg.consistency_window_s;  /* there by its sigma: the monitor's window */
        } else if (g->rate_weight > 0) {
            const ta_real rate = g->info_rate[q] / g->rate_weight;
            if (rate > 0) {
                eta = (1 / (sc * sc) - y) / rate;
                eta = eta > g->cfg.eta_max_s ? -1 : eta;
            }
        }
        g->out.eta_s[q] = eta;
    }
    g->have_tick = 1;
}

static int enabled(const ta_guide *g, int m)
{
    return (g->cfg.manoeuvres & (1u << (m + 1))) != 0;
}

/* A cycle's end: each quantity's best manoeuvre and the one asked. */
static void choose(ta_guide *g)
{
    const int drive = TA_MAN_DRIVE - 1;
    ta_real score[TA_GUIDE_MANOEUVRES];
    int m, q, best = -1;
    for (m = 0; m < TA_GUIDE_MANOEUVRES; ++m) {
        score[m] = 0;
        for (q = 0; q < TA_GUIDE_QUANTITIES; ++q) {
            g->out.gain[m][q] = g->gain[m][q];
            score[m] += g->gain[m][q];
        }
    }
    for (q = 0; q < TA_GUIDE_QUANTITIES; ++q) {
        int bq = -1;
        if ((g->pending & (1u << q)) == 0) {
            g->out.best[q] = TA_MAN_NONE;
            continue;
        }
        for (m = 0; m < TA_GUIDE_MANOEUVRES; ++m) {
            if (m != drive && enabled(g, m) && (bq < 0 || g->gain[m][q] > g->gain[bq][q])) {
                bq = m;
            }
        }
        g->out.best[q] = bq >= 0 && g->gain[bq][q] > CLEARLY_MORE * g->gain[drive][q] + CLEARLY_FLOOR
                             ? (uint32_t)(bq + 1) : TA_MAN_DRIVE;
    }
    for (m = 0; m < TA_GUIDE_MANOEUVRES; ++m) {
        if (m != drive && enabled(g, m) && (best < 0 || score[m] > score[best])) {
            best = m;
        }
    }
    if (g->pending == 0) {
        /* nothing lacks information: everything converged, or waits for its flag */
        int all = 1;
        for (q = 0; q < TA_GUIDE_QUANTITIES; ++q) {
            all &= !g->sigma_estimated[q] || flagged(g->flags, q);
        }
        g->out.next = all ? TA_MAN_NONE : TA_MAN_DRIVE;
    } else {
        g->out.next = best >= 0 && score[best] > CLEARLY_MORE * score[drive] + CLEARLY_FLOOR
                          ? (uint32_t)(best + 1) : TA_MAN_DRIVE;
    }
    for (q = 0; q < TA_GUIDE_BIASES; ++q) {
        int bq = -1;
        for (m = 0; m < TA_GUIDE_MANOEUVRES; ++m) {
            g->out.bias_gain[m][q] = g->bias_gain[m][q];
            if (m != drive && enabled(g, m) && (bq < 0 || g->bias_gain[m][q] > g->bias_gain[bq][q])) {
                bq = m;
            }
        }
        g->out.best_bias[q] = bq >= 0 && g->bias_gain[bq][q] >
                                             CLEARLY_MORE * g->bias_gain[drive][q] + CLEARLY_FLOOR
                                  ? (uint32_t)(bq + 1) : TA_MAN_DRIVE;
    }
    m = g->out.next == TA_MAN_NONE ? drive : (int)g->out.next - 1;
    for (q = 0; q < TA_GUIDE_QUANTITIES; ++q) {
        g->out.eta_asked_s[q] = (g->pending & (1u << q)) == 0 ? 0
                                : g->arrived_at[m][q] > 0
                                    ? (ta_real)g->arrived_at[m][q] * g->cfg.step_s : -1;
    }
    g->out.cycles++;
}

/* A manoeuvre's start: the motion it starts from, P read off the filter's factors, the
 * starting sigmas. O(TA_NX^3). */
static void start_manoeuvre(ta_guide *g, const ta_filter *f, const ta_epoch *e)
{
    const ta_real vh = ta_sqrt(e->ins1.vel[0] * e->ins1.vel[0] + e->ins1.vel[1] * e->ins1.vel[1]);
    int q;
    g->lat = e->ins1.lat;
    g->alt = e->ins1.alt;
    g->speed = vh > g->cfg.speed_mps ? vh : g->cfg.speed_mps;
    g->heading = e->ins1.heading;
    g->pitch = e->ins1.pitch;
    g->roll = e->ins1.roll;
    ta_ud_to_cov(&f->cov, g->p);
    for (q = 0; q < TA_GUIDE_QUANTITIES; ++q) {
        const ta_real v = g->p[state_of(q)][state_of(q)];
        g->sig0[q] = v > 0 ? ta_sqrt(v) : 0;
    }
    for (q = 0; q < TA_GUIDE_BIASES; ++q) {
        g->bias0[q] = g->p[TA_X_EPS_X + q][TA_X_EPS_X + q];
    }
}

/* After each step: a quantity that reached its converged sigma is marked with the step. */
static void mark_arrivals(ta_guide *g, const ta_filter *f)
{
    int q;
    for (q = 0; q < TA_GUIDE_QUANTITIES; ++q) {
        const ta_real sc = converged_sigma(f, q);
        if (g->arrived[q] == 0 && g->p[state_of(q)][state_of(q)] < sc * sc) {
            g->arrived[q] = (uint16_t)(g->step + 1);
        }
    }
}

/* A manoeuvre's end: the share of each asking quantity's missing information it brought, in
 * [0, 1]; one that got there scores 1 plus the share of the horizon left when it did (in
 * (1, 2)), so that of two manoeuvres that both would converge it, the quicker wins. */
static void end_manoeuvre(ta_guide *g, const ta_filter *f)
{
    int q;
    for (q = 0; q < TA_GUIDE_QUANTITIES; ++q) {
        const ta_real v = g->p[state_of(q)][state_of(q)], sc = converged_sigma(f, q);
        ta_real gain = 0;
        if ((g->pending & (1u << q)) != 0 && g->sig0[q] > sc && v > 0) {
            const ta_real y0 = 1 / (g->sig0[q] * g->sig0[q]);
            gain = (1 / v - y0) / (1 / (sc * sc) - y0);
            gain = gain < 0 ? 0 : (gain > 1 ? 1 : gain);
            if (g->arrived[q] > 0) {
                gain = 2 - (ta_real)g->arrived[q] / (ta_real)g->steps;
            }
        }
        g->gain[g->man][q] = gain;
        g->arrived_at[g->man][q] = g->arrived[q];
    }
    for (q = 0; q < TA_GUIDE_BIASES; ++q) {     /* eps x, y, z and nab x, y, z are contiguous */
        const ta_real v = g->p[TA_X_EPS_X + q][TA_X_EPS_X + q];
        ta_real gain = g->bias0[q] > 0 ? 1 - v / g->bias0[q] : 0;
        g->bias_gain[g->man][q] = gain < 0 ? 0 : (gain > 1 ? 1 : gain);
    }
}

ta_status ta_guide_step(ta_guide *g, const ta_filter *f, const ta_epoch *e)
{
    int q;
    if (g == NULL || f == NULL || e == NULL) {
        return TA_ERR_ARG;
    }
    if (!ta_initialised(f)) {
        return TA_OK;
    }
    if (g->have_tick && e->t_us <= g->t_last_us) {   /* a new time line: the rates anew */
        g->have_tick = 0;
        g->busy = 0;
        g->rate_weight = 0;
        memset(g->info_rate, 0, sizeof g->info_rate);
    }
    g->t_last_us = e->t_us;
    g->epochs_tick++;
    if (!g->have_tick || e->t_us - g->t_tick_us >= 1000000) {
        const ta_real span = g->have_tick ? ta_us_real(e->t_us - g->t_tick_us) * TA_R(1e-6) : 1;
        g->rate_hz = g->have_tick ? (ta_real)g->epochs_tick / span : f->cfg.rate_hz;
        tick(g, f, e->t_us, span);
        g->t_tick_us = e->t_us;
        g->epochs_tick = 0;
        return TA_OK;     /* the tick's O(n^2) is this call's work */
    }
    if (!g->busy) {
        if (e->t_us < g->next_cycle_us) {
            return TA_OK;
        }
        g->busy = 1;
        g->man = 0;
        g->step = -1;
        g->next_cycle_us = e->t_us + ta_span_us(g->cfg.period_s * TA_R(1e6));
        g->pending = 0;
        for (q = 0; q < TA_GUIDE_QUANTITIES; ++q) {
            if (g->sigma_estimated[q] && !flagged(g->flags, q) &&
                g->sigma[q] >= converged_sigma(f, q)) {
                g->pending |= 1u << q;
            }
        }
    }
    while (g->man < TA_GUIDE_MANOEUVRES && !enabled(g, g->man)) {
        memset(g->gain[g->man], 0, sizeof g->gain[g->man]);
        memset(g->bias_gain[g->man], 0, sizeof g->bias_gain[g->man]);
        memset(g->arrived_at[g->man], 0, sizeof g->arrived_at[g->man]);
        g->man++;
    }
    if (g->man == TA_GUIDE_MANOEUVRES) {
        choose(g);
        g->busy = 0;
        return TA_OK;
    }
    if (g->step < 0) {
        start_manoeuvre(g, f, e);
        memset(g->arrived, 0, sizeof g->arrived);
        g->step = 0;
        return TA_OK;
    }
    ta_guide_predict_step(g, f, g->man, ((ta_real)g->step + TA_R(0.5)) * g->cfg.step_s);
    mark_arrivals(g, f);
    if (++g->step < g->steps) {
        return TA_OK;
    }
    end_manoeuvre(g, f);
    g->step = -1;
    g->man++;
    return TA_OK;
}
