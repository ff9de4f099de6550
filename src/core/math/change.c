#include "math/change.h"

#include <string.h>

static ta_real sq(ta_real v)
{
    return v * v;
}

void ta_watch_open(ta_change_watch *w, int64_t t_us, const ta_watch_values *e, int quiet)
{
    w->t_us = t_us;
    memcpy(w->angle, e->angle, sizeof w->angle);
    memcpy(w->sigma, e->sigma, sizeof w->sigma);
    memcpy(w->lever, e->lever, sizeof w->lever);
    memcpy(w->sigma_lever, e->sigma_lever, sizeof w->sigma_lever);
    w->state = 1;
    w->quiet = quiet != 0;
}

int ta_watch_tick(ta_change_watch *w, int64_t t_us, const ta_watch_values *e, int lever, int settled)
{
    ta_change *c = &w->kept[(w->n + TA_CHANGES_KEPT - 1) % TA_CHANGES_KEPT];
    ta_real d_mis = 0, d_lev = 0;
    int i, out = 0;
    for (i = 0; i < 3; ++i) {
        d_mis += sq(e->angle[i] - w->angle[i]) / (sq(e->sigma[i]) + sq(w->sigma[i]));
        if (lever) {
            d_lev += sq(e->lever[i] - w->lever[i]) / (sq(e->sigma_lever[i]) + sq(w->sigma_lever[i]));
        }
    }
    /* found: far beyond the band at any time, or beyond it once the new estimate settled (before,
     * its sigmas are those of an estimate still converging, and a mid-drive start's dpsi is
     * overconfident: docs/results.md) */
    if (w->state == 1 && (d_mis > TA_WATCH_CHI2_EARLY || d_lev > TA_WATCH_CHI2_EARLY ||
                          (settled && (d_mis > TA_WATCH_CHI2 || d_lev > TA_WATCH_CHI2)))) {
        c = &w->kept[w->n % TA_CHANGES_KEPT];
        w->n++;
        c->t_us = w->t_us;
        c->t_found_us = t_us;
        memcpy(c->before, w->angle, sizeof c->before);
        memcpy(c->lever_before, w->lever, sizeof c->lever_before);
        c->reconverged = 0;
        w->state = 2;
        out |= TA_WATCH_FOUND;
    }
    if (w->state == 2) {
        memcpy(c->after, e->angle, sizeof c->after);
        memcpy(c->lever_after, e->lever, sizeof c->lever_after);
    }
    if (!settled) {
        return out;
    }
    if (w->state == 2) {
        c->reconverged = 1;
    } else {
        out |= TA_WATCH_SAME;
    }
    w->state = 0;
    return out | TA_WATCH_SETTLED;
}

int ta_watch_settled(const ta_watch_values *e, ta_real conv_rad, int lever, ta_real conv_m)
{
    int i;
    for (i = 0; i < 3; ++i) {
        if (!(e->sigma[i] < conv_rad) || (lever && !(e->sigma_lever[i] < conv_m))) {
            return 0;
        }
    }
    return 1;
}

int ta_watch_changes(const ta_change_watch *w, ta_change *out, int max)
{
    int n = 0;
    while (n < max && (uint32_t)n < w->n && n < TA_CHANGES_KEPT) {
        out[n] = w->kept[(w->n - 1 - (uint32_t)n) % TA_CHANGES_KEPT];
        ++n;
    }
    return n;
}

int ta_watch_supported(const ta_nis nis[2])
{
    return nis[0].out_rate <= TA_WATCH_MAX_OUT_RATE && nis[1].out_rate <= TA_WATCH_MAX_OUT_RATE;
}
