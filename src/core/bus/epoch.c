/* An assembled epoch (the contract's or a vendor's) onto its INS's time line (tag unwrapped,
 * clock restarts, position carried between position fixes), paired with the other INS's and
 * stepped through the filter; the estimate outputs scheduled on the INS time line. */
#include "bus/bus_internal.h"
#include "filter/filter_internal.h"
#include "math/earth.h"
#include "math/numeric.h"
#include "vendor/vendor.h"

/* Estimate outputs follow the INS time line: one group per out_period_us of INS1 time tags,
 * due at the step that reaches it. A slow host then sends them late, never fewer of them. A
 * jump of the time line (gap, clock restart) starts the cadence again at that epoch. */
void ta_bus_schedule(ta_bus *b, int64_t t_us)
{
    const int64_t p = (int64_t)b->cfg.out_period_us;
    if (p == 0) {
        return;
    }
    if (b->have_out_t && t_us < b->next_out_t_us && t_us >= b->next_out_t_us - 2 * p) {
        return; /* not yet */
    }
    b->out_pending = 1;
    b->next_out_t_us = b->have_out_t && t_us >= b->next_out_t_us && t_us - b->next_out_t_us < p
                           ? b->next_out_t_us + p
                           : t_us + p;
    b->have_out_t = 1;
}

/* The pairing's counters, as the bus layer's (bus.h keeps them in ta_bus_counters). */
static void sync_pair_counts(ta_bus *b)
{
    b->count.paired = b->pair.count.paired;
    b->count.interpolated = b->pair.count.interpolated;
    b->count.unpaired = b->pair.count.unpaired;
}

/* Step the filter with every epoch the pairing now has. The epoch lives in b, not on the
 * stack: this sits below ta_step in the deepest call chain. */
static void pair_and_step(ta_bus *b)
{
    ta_epoch *e = &b->step;
    while (ta_pair_next(&b->pair, e) > 0) {
        ta_status st;
        b->have_paired = 1;
        b->last_pair_rx_us = b->last_rx_us;
        e->has_specific_force = 0;
        e->f_b1[0] = e->f_b1[1] = e->f_b1[2] = 0;
        st = ta_step(&b->filter, e);
        if (st < 0) {
            ++b->count.step_errors;
        } else {
            b->comp_ins2 = e->ins2;
            b->have_comp = 1;
            if (b->guide_plug != NULL) {
                b->guide_plug->step(b, e);
            }
            ta_bus_schedule(b, e->t_us);
        }
        if (b->hook != NULL) {
            b->hook(b->hook_user, &b->filter, e, st);
        }
    }
    sync_pair_counts(b);
}

/* Position at time t: the received one, or the last one advanced with the mean velocity. */
static int epoch_position(ta_bus *b, ta_bus_ins *s, const ta_bus_slot *sl, int64_t t,
                          ta_ins_sample *out)
{
    if ((sl->need & NEED_POS) == NEED_POS) {
        s->pos[0] = sl->lat;
        s->pos[1] = sl->lon;
        s->pos[2] = sl->alt;
        s->pos_fix_t_us = t;
        s->have_pos = 1;
    } else if (s->have_pos && t - s->pos_fix_t_us <= (int64_t)b->cfg.pos_max_age_us) {
        const ta_real dt = ta_us_real(t - s->pos_t_us) * TA_R(1e-6);
        ta_real rm, rn, v[3];
        int i;
        for (i = 0; i < 3; ++i) {
            v[i] = TA_R(0.5) * (s->pos_vel[i] + out->vel[i]);
        }
        ta_earth_radii(s->pos[0], &rm, &rn);
        s->pos[0] += v[1] * dt / (rm + s->pos[2]);
        s->pos[1] += v[0] * dt / ((rn + s->pos[2]) * ta_cos(s->pos[0]));
        s->pos[2] += v[2] * dt;
    } else {
        return 0;
    }
    s->pos_t_us = t;
    s->pos_vel[0] = out->vel[0];
    s->pos_vel[1] = out->vel[1];
    s->pos_vel[2] = out->vel[2];
    out->lat = s->pos[0];
    out->lon = s->pos[1];
    out->alt = s->pos[2];
    return 1;
}

void ta_bus_deliver(ta_bus *b, int ins, const ta_bus_slot *sl, int64_t now)
{
    const unsigned valid = TA_NAV_READY | TA_VALID_ATT | TA_VALID_VEL;
    ta_bus_ins *s = &b->ins[ins];
    ta_bus_epoch *e = &b->incoming;
    int64_t t;
    if ((sl->flags & valid) != valid) {
        ++b->count.invalid;
        return;
    }
    if (s->have_tag) {
        int64_t d = (int64_t)((sl->tag - s->last_tag) & TAG_MASK);
        if (d >= (int64_t)1 << 47) {
            d -= (int64_t)1 << 48;
        }
        t = s->last_t_us + d;
        if (d < -CLOCK_RESTART_US) {
            ++b->count.clock_restarts;
            t = (int64_t)sl->tag;
            ta_pair_reset(&b->pair);
            sync_pair_counts(b);
            if (!ta_rebase_pending(&b->filter)) { /* the other INS's restart needs no second one */
                (void)ta_rebase(&b->filter);
            }
        } else if (d <= 0) {
            ++b->count.late;
            return;
        }
    } else {
        t = (int64_t)sl->tag;
    }
    s->have_tag = 1;
    s->last_tag = sl->tag;
    s->last_t_us = t;
    e->t_us = t;
    e->s.heading = sl->att[0];
    e->s.pitch = sl->att[1];
    e->s.roll = sl->att[2];
    e->s.vel[0] = sl->vel[0];
    e->s.vel[1] = sl->vel[1];
    e->s.vel[2] = sl->vel[2];
    if (!epoch_position(b, s, sl, t, &e->s)) {
        ++b->count.no_position;
        return;
    }
    ++b->count.epochs[ins];
    ta_bus_heard(b, s, now);
    if (b->tx_plug != NULL) {   /* transfer alignment: INS1's record to the slave's filter */
        b->tx_plug->master(b, t, &e->s);
        return;
    }
    (void)ta_pair_push(&b->pair, ins, e);
    pair_and_step(b);
}
