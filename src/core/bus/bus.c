/* The bus layer (twinalign/bus.h): assembly, pairing, output schedule. */
#include <string.h>

#include "twinalign/bus.h"

#include "bus/can_codec.h"
#include "math/earth.h"
#include "filter/filter_internal.h"
#include "settings/settings.h"
#include "twinalign/keys.h"
#include "math/numeric.h"
#include "vendor/vendor.h"

#define TAG_MASK 0xFFFFFFFFFFFFull /* 48-bit time tag */
#define NEED_CORE 0x0Fu            /* Time, Attitude, RollVelE, VelNU */
#define NEED_POS 0x30u             /* LatAlt, Longitude */
#define CLOCK_RESTART_US 1000000   /* a tag this far back: the INS clock restarted */
#define STAMP_JUMP_US 10000000     /* a vendor stamp this far ahead of the last: restarted too */
#define MAP_RESET_US 100000        /* a GPS tie this far from the last: the clock jumped */
#define MAP_GAIN_SHIFT 4           /* each GPS tie moves the clock map by 1/16 of its residual */

enum { SLOT_FREE, SLOT_OPEN, SLOT_WAITING, SLOT_DONE };

void ta_bus_config_default(ta_bus_config *c)
{
    if (c == NULL) {
        return;
    }
    memset(c, 0, sizeof *c);
    ta_keys_default(TA_KEYS_BUS, c);
}

ta_status ta_bus_init(ta_bus *b, const ta_bus_config *cfg, const ta_config *fcfg)
{
    ta_status st;
    if (b == NULL || cfg == NULL || fcfg == NULL || ta_bus_config_problem(cfg) != NULL) {
        return TA_ERR_ARG;
    }
    st = ta_init(&b->filter, fcfg);
    if (st != TA_OK) {
        return st;
    }
    memset(b, 0, sizeof *b);
    b->cfg = *cfg;
    (void)ta_pair_init(&b->pair, cfg->pair_max_span_us); /* span > 0: checked above */
    (void)ta_init(&b->filter, fcfg);
    {   /* a vendor INS's resolution, where the configuration leaves it 0 */
        ta_config *c = &b->filter.cfg;
        int i;
        for (i = 0; i < 2; ++i) {
            ta_real att, vel;
            ta_vendor_lsb(cfg->profile[i], &att, &vel);
            c->att_lsb_arcsec[i] = c->att_lsb_arcsec[i] > 0 ? c->att_lsb_arcsec[i] : att;
            c->vel_lsb_mps[i] = c->vel_lsb_mps[i] > 0 ? c->vel_lsb_mps[i] : vel;
        }
        (void)ta_pair_time_config(&b->pair, c);
    }
    return TA_OK;
}

ta_status ta_bus_attach_transfer(ta_bus *b, ta_tx *tx, const ta_tx_config *cfg)
{
    if (b == NULL || tx == NULL || cfg == NULL || b->cfg.profile[1] != TA_PROFILE_IMU ||
        ta_tx_init(tx, cfg) != TA_OK) {
        return TA_ERR_ARG;
    }
    b->tx = tx;
    return TA_OK;
}

void ta_bus_set_hook(ta_bus *b, ta_bus_step_hook fn, void *user)
{
    if (b != NULL) {
        b->hook = fn;
        b->hook_user = user;
    }
}

void ta_bus_report(ta_bus *b, uint32_t flags, uint32_t latency_us)
{
    if (b == NULL) {
        return;
    }
    b->host_flags |= flags;
    if ((flags & TA_BUS_HOST_RESUMED) && ta_initialised(&b->filter)) {
        /* a restored filter's time offset is relative to the shift it was paired with */
        (void)ta_pair_set_shift(&b->pair, ta_time_shift(&b->filter));
    }
    if (latency_us > b->worst_latency_us) {
        b->worst_latency_us = latency_us;
    }
}

int ta_bus_rx_ids(const ta_bus_config *c, uint32_t ids[TA_BUS_MAX_RX_IDS])
{
    int n = 0, i, k;
    if (c == NULL || ids == NULL) {
        return -1;
    }
    for (i = 0; i < 2; ++i) {
        uint32_t own[TA_VENDOR_MAX_IDS];
        int m = ta_vendor_id_list(c->profile[i], own);
        if (c->profile[i] == TA_PROFILE_TWINALIGN) {
            for (k = 0; k < TA_BUS_MSGS; ++k) {
                own[k] = c->ins_base[i] + (uint32_t)k;
            }
            m = TA_BUS_MSGS;
        } else if (c->profile[i] == TA_PROFILE_IMU) {
            own[0] = c->ins_base[i] + TA_IMU_MSG_A;
            own[1] = c->ins_base[i] + TA_IMU_MSG_B;
            m = 2;
        }
        for (k = 0; k < m; ++k) {
            ids[n++] = own[k] + c->id_offset[i];
        }
    }
    return n;
}

/* How long INS s may be silent and still be alive: stream_timeout_us, or three of its own
 * epoch periods for a stream slower than that (a 10 Hz master would read silent between its
 * epochs otherwise). */
static int64_t silence_allowed(const ta_bus *b, const ta_bus_ins *s)
{
    const int64_t own = 3 * s->period_us, cfg = (int64_t)b->cfg.stream_timeout_us;
    return own > cfg ? own : cfg;
}

/* A complete epoch of INS s received at now: alive, and its period followed (1/8 of each
 * interval's change; an interval beyond four allowed silences is an outage, not the rate). */
static void heard(const ta_bus *b, ta_bus_ins *s, int64_t now)
{
    if (s->alive) {
        const int64_t d = now - s->last_rx_us;
        if (d > 0 && d <= 4 * silence_allowed(b, s)) {
            s->period_us = s->period_us == 0 ? d : s->period_us + (d - s->period_us) / 8;
        }
    }
    s->alive = 1;
    s->last_rx_us = now;
}

int ta_bus_alive(const ta_bus *b, int ins)
{
    const ta_bus_ins *s;
    if (b == NULL || ins < 0 || ins > 1) {
        return 0;
    }
    s = &b->ins[ins];
    return s->alive && b->last_rx_us - s->last_rx_us <= silence_allowed(b, s);
}

/* ---- pairing ---------------------------------------------------------------------------- */

/* Estimate outputs follow the INS time line: one group per out_period_us of INS1 time tags,
 * due at the step that reaches it. A slow host then sends them late, never fewer of them. A
 * jump of the time line (gap, clock restart) starts the cadence again at that epoch. */
static void schedule_on_ins_time(ta_bus *b, int64_t t_us)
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
            schedule_on_ins_time(b, e->t_us);
        }
        if (b->hook != NULL) {
            b->hook(b->hook_user, &b->filter, e, st);
        }
    }
    sync_pair_counts(b);
}

/* ---- assembly --------------------------------------------------------------------------- */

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
        const ta_real dt = (ta_real)(t - s->pos_t_us) * TA_R(1e-6);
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

/* Transfer alignment: a record fused since `fused` puts the estimate on the INS time line. */
static void after_tx(ta_bus *b, uint32_t fused)
{
    if (b->tx->count.fused != fused) {
        b->have_paired = 1;
        b->last_pair_rx_us = b->last_rx_us;
        ++b->count.paired;
        schedule_on_ins_time(b, b->tx->t_fused_us);
    }
}

/* An IMU2_A or IMU2_B frame (transfer alignment): A opens a sample, B with A's counter
 * completes it; the full time tag is the one nearest the last sample's, or INS1's. */
static void take_imu(ta_bus *b, int msg, const ta_can_frame *fr, int64_t now)
{
    ta_imu_part p;
    ta_bus_ins *s = &b->ins[1];
    (void)ta_codec_decode_imu(msg, fr->data, &p);
    if (msg == TA_IMU_MSG_A) {
        if (b->imu.open) {
            ++b->count.incomplete;    /* the previous sample's B never came */
        }
        b->imu.open = 1;
        b->imu.counter = p.counter;
        b->imu.t_low = p.t_low;
        b->imu.rx_us = now;
        b->imu.dang_xy[0] = p.v[0];
        b->imu.dang_xy[1] = p.v[1];
        return;
    }
    if (!b->imu.open || p.counter != b->imu.counter ||
        now - b->imu.rx_us > (int64_t)b->cfg.epoch_timeout_us) {
        ++b->count.incomplete;
        b->imu.open = 0;
        return;
    }
    b->imu.open = 0;
    {
        const int have_ref = b->imu.have_t || b->ins[0].have_tag;
        const int64_t ref = b->imu.have_t ? b->imu.t_us : b->ins[0].last_t_us;
        ta_imu_sample *u = &b->imu.s;
        uint32_t fused;
        int64_t d;
        int st;
        if (!have_ref || b->tx == NULL) {
            ++b->count.no_clock;
            return;
        }
        d = (int64_t)((b->imu.t_low - (uint32_t)((uint64_t)ref & 0xFFFFFFu)) & 0xFFFFFFu);
        if (d >= (int64_t)1 << 23) {
            d -= (int64_t)1 << 24;
        }
        u->t_us = ref + d;
        u->dang[0] = b->imu.dang_xy[0];
        u->dang[1] = b->imu.dang_xy[1];
        u->dang[2] = p.v[0];
        u->dvel[0] = p.v[1];
        u->dvel[1] = p.v[2];
        u->dvel[2] = p.v[3];
        fused = b->tx->count.fused;
        st = ta_tx_imu(b->tx, u);
        if (st == TA_ERR_TIME_ORDER) {
            ++b->count.late;
            return;
        }
        if (st < 0) {            /* too soon after the last one, or an increment beyond bounds */
            ++b->count.step_errors;
            return;
        }
        b->imu.have_t = 1;
        b->imu.t_us = u->t_us;
        ++b->count.epochs[1];
        heard(b, s, now);
        after_tx(b, fused);
    }
}

static void deliver(ta_bus *b, int ins, const ta_bus_slot *sl, int64_t now)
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
    heard(b, s, now);
    if (b->tx != NULL) {        /* transfer alignment: INS1's record to the slave's filter */
        const uint32_t fused = b->tx->count.fused;
        if (ta_tx_master(b->tx, t, &e->s) < 0) {
            ++b->count.step_errors;
        }
        after_tx(b, fused);
        return;
    }
    (void)ta_pair_push(&b->pair, ins, e);
    pair_and_step(b);
}

static int older(uint8_t a, uint8_t b)
{
    return (int8_t)(uint8_t)(a - b) < 0;
}

/* Release complete epochs in counter order, each once no older epoch is still open. */
static void flush(ta_bus *b, int ins, int64_t now)
{
    ta_bus_slot *sl = b->ins[ins].slot;
    for (;;) {
        int i, w = -1;
        for (i = 0; i < TA_BUS_SLOTS; ++i) {
            if (sl[i].state == SLOT_WAITING && (w < 0 || older(sl[i].counter, sl[w].counter))) {
                w = i;
            }
        }
        if (w < 0) {
            return;
        }
        for (i = 0; i < TA_BUS_SLOTS; ++i) {
            if (sl[i].state == SLOT_OPEN && older(sl[i].counter, sl[w].counter)) {
                return;
            }
        }
        sl[w].state = SLOT_DONE;
        if (b->cfg.clock[ins] == TA_CLOCK_RECEIVE) { /* the epoch's first frame's receive time */
            sl[w].tag = (uint64_t)sl[w].first_rx_us & TAG_MASK;
        }
        deliver(b, ins, &sl[w], now);
    }
}

static void expire(ta_bus *b, int64_t now)
{
    const int64_t timeout = (int64_t)b->cfg.epoch_timeout_us;
    int ins, i;
    if (!b->have_expiry || now <= b->expiry_us) {
        return; /* the common case: one comparison per frame */
    }
    b->have_expiry = 0;
    for (ins = 0; ins < 2; ++ins) {
        ta_bus_slot *sl = b->ins[ins].slot;
        int freed = 0;
        for (i = 0; i < TA_BUS_SLOTS; ++i) {
            if (sl[i].state != SLOT_OPEN && sl[i].state != SLOT_DONE) {
                continue;
            }
            if (now - sl[i].first_rx_us > timeout) {
                if (sl[i].state == SLOT_OPEN) {
                    ++b->count.incomplete;
                    freed = 1;
                }
                sl[i].state = SLOT_FREE;
            } else if (!b->have_expiry || sl[i].first_rx_us + timeout < b->expiry_us) {
                b->have_expiry = 1;
                b->expiry_us = sl[i].first_rx_us + timeout;
            }
        }
        if (freed) {
            flush(b, ins, now);
        }
    }
}

/* The slot of an epoch counter: its own, a free one, or the oldest one evicted. NULL for a
 * frame of an epoch already delivered. */
static ta_bus_slot *slot_for(ta_bus *b, int ins, uint8_t counter, int64_t now)
{
    ta_bus_slot *sl = b->ins[ins].slot;
    int i, pick = -1;
    for (i = 0; i < TA_BUS_SLOTS; ++i) {
        if (sl[i].state != SLOT_FREE && sl[i].counter == counter) {
            if (sl[i].state == SLOT_DONE) {
                ++b->count.duplicates;
                return NULL;
            }
            return &sl[i];
        }
    }
    for (i = 0; i < TA_BUS_SLOTS && pick < 0; ++i) {
        if (sl[i].state == SLOT_FREE) {
            pick = i;
        }
    }
    for (i = 0; i < TA_BUS_SLOTS && pick < 0; ++i) { /* forget the oldest delivered epoch */
        if (sl[i].state == SLOT_DONE) {
            int j;
            pick = i;
            for (j = i + 1; j < TA_BUS_SLOTS; ++j) {
                if (sl[j].state == SLOT_DONE && sl[j].first_rx_us < sl[pick].first_rx_us) {
                    pick = j;
                }
            }
        }
    }
    if (pick < 0) { /* all open or waiting: give up the oldest open epoch */
        for (i = 0; i < TA_BUS_SLOTS; ++i) {
            if (sl[i].state == SLOT_OPEN && (pick < 0 || older(sl[i].counter, sl[pick].counter))) {
                pick = i;
            }
        }
        TA_ASSERT(pick >= 0); /* every slot is open or waiting, and a waiting one needs an open
                                 older one: some slot is open */
        ++b->count.incomplete;
        sl[pick].state = SLOT_FREE;
        flush(b, ins, now);
    }
    sl[pick].state = SLOT_OPEN;
    sl[pick].counter = counter;
    sl[pick].have = 0;
    sl[pick].need = 0xFFu; /* unknown until the Time frame */
    sl[pick].flags = 0;
    sl[pick].first_rx_us = now;
    if (!b->have_expiry || now + (int64_t)b->cfg.epoch_timeout_us < b->expiry_us) {
        b->have_expiry = 1;
        b->expiry_us = now + (int64_t)b->cfg.epoch_timeout_us;
    }
    return &sl[pick];
}

/* ---- vendor groups ------------------------------------------------------------------------
 * A vendor unit sends an output group as consecutive frames without a counter: the frame
 * with the group's time stamp opens it (SBG: EKF_INFO), attitude and velocity frames complete
 * it, position frames join it when they come (they may come at a lower rate). A group is
 * delivered once every part is in, when the next group opens, or epoch_timeout_us after it
 * opened; without attitude or velocity it is incomplete. Frames before any opener open a group
 * without a time stamp, which is incomplete. The unit's raw 32-bit stamps are unwrapped; a
 * stamp more than 1 s back or 10 s ahead of the last is a restart of the unit, and its clock
 * is then tied to GPS time anew. The tie (SBG: UTC_0, a stamp and the GPS time of week in ms;
 * Xsens: UtcTime, the open group's UTC) is taken from the first such frame and then moved by
 * 1/16 of each later one's residual (the rounding averages out), and taken anew when one is
 * 100 ms off. A unit whose opener carries GPS time itself (OxTS's DateTime) needs no tie. GPS
 * time of week is made continuous across week ends. */

static int64_t unit_time(ta_bus_ins *s, uint32_t raw)
{
    int64_t d;
    if (!s->have_stamp) {
        s->have_stamp = 1;
        s->last_stamp = raw;
        s->stamp_us = (int64_t)raw;
        return s->stamp_us;
    }
    d = (int64_t)(uint32_t)(raw - s->last_stamp);
    if (d >= (int64_t)1 << 31) {
        d -= (int64_t)1 << 32;
    }
    if (d < -CLOCK_RESTART_US || d > STAMP_JUMP_US) {  /* the unit restarted: a new clock */
        s->have_map = 0;
        s->last_stamp = raw;
        s->stamp_us = (int64_t)raw;
        return s->stamp_us;
    }
    if (d > 0) {
        s->last_stamp = raw;
        s->stamp_us += d;
        return s->stamp_us;
    }
    return s->stamp_us + d;
}

/* GPS time of week [us] made continuous across week ends. */
static int64_t unwrap_tow(ta_bus_ins *s, int64_t tow_us)
{
    const int64_t week_us = INT64_C(604800000000);
    if (!s->have_tow) {
        s->have_tow = 1;
        s->tow_us = tow_us;
    } else {
        int64_t d = tow_us - s->last_tow_us;
        if (d < -week_us / 2) {
            d += week_us;  /* a new week */
        } else if (d > week_us / 2) {
            d -= week_us;
        }
        s->tow_us += d;
    }
    s->last_tow_us = tow_us;
    return s->tow_us;
}

/* The unit's unwrapped time t is GPS time of week tow_us. */
static void tie_clock(ta_bus_ins *s, int64_t t, int64_t tow_us)
{
    const int64_t m = unwrap_tow(s, tow_us) - t;
    if (!s->have_map || m - s->map_us > MAP_RESET_US || s->map_us - m > MAP_RESET_US) {
        s->have_map = 1;
        s->map_us = m;
    } else {
        const int64_t r = m - s->map_us;  /* shifted as a magnitude: no rounding of negatives */
        s->map_us += r >= 0 ? r >> MAP_GAIN_SHIFT : -((-r) >> MAP_GAIN_SHIFT);
    }
}

#define GRP_STAMP (1u << TA_VP_GROUP)
#define GRP_CORE ((1u << TA_VP_ATT) | (1u << TA_VP_VEL))
#define GRP_POS ((1u << TA_VP_POS) | (1u << TA_VP_ALT))

static void close_group(ta_bus *b, int ins, int64_t now)
{
    ta_bus_ins *s = &b->ins[ins];
    ta_bus_slot *sl = &b->vendor_slot;
    int64_t t;
    if (!s->grp_open) {
        return;
    }
    s->grp_open = 0;
    if ((s->grp_have & (GRP_STAMP | GRP_CORE)) != (GRP_STAMP | GRP_CORE)) {
        ++b->count.incomplete;
        return;
    }
    if (ta_vendor_has_status(b->cfg.profile[ins]) &&
        (!s->have_status || now - s->status_rx_us > (int64_t)b->cfg.status_max_age_us)) {
        ++b->count.no_clock;
        return;
    }
    if (b->cfg.clock[ins] == TA_CLOCK_RECEIVE) {
        t = s->grp_rx_us;
    } else if (s->grp_gps) {
        t = s->grp_t_us;
    } else if (s->have_map) {
        t = s->grp_t_us + s->map_us;
    } else {
        ++b->count.no_clock;
        return;
    }
    memset(sl, 0, sizeof *sl);
    sl->flags = (uint8_t)ta_vendor_validity(b->cfg.profile[ins], s->status);
    sl->need = (s->grp_have & GRP_POS) == GRP_POS && (sl->flags & TA_VALID_POS) ? NEED_POS : 0u;
    sl->tag = (uint64_t)t & TAG_MASK;
    memcpy(sl->att, s->grp_att, sizeof sl->att);
    memcpy(sl->vel, s->grp_vel, sizeof sl->vel);
    sl->lat = s->grp_pos[0];
    sl->lon = s->grp_pos[1];
    sl->alt = s->grp_alt;
    deliver(b, ins, sl, now);
}

static void open_group(ta_bus_ins *s, int64_t now)
{
    s->grp_open = 1;
    s->grp_have = 0;
    s->grp_rx_us = now;
}

static void take_vendor(ta_bus *b, int ins, const ta_vendor_part *p, int64_t now)
{
    ta_bus_ins *s = &b->ins[ins];
    const uint16_t bit = (uint16_t)(1u << p->kind);
    switch (p->kind) {
    case TA_VP_GROUP:
    case TA_VP_GROUP_GPS:
        close_group(b, ins, now);
        open_group(s, now);
        s->grp_have = GRP_STAMP;
        s->grp_gps = p->kind == TA_VP_GROUP_GPS;
        s->grp_t_us = s->grp_gps ? unwrap_tow(s, p->ref_us) : unit_time(s, p->stamp);
        return;
    case TA_VP_GROUP_TIE:
        if (s->grp_open && (s->grp_have & GRP_STAMP) && !s->grp_gps) {
            tie_clock(s, s->grp_t_us, p->ref_us);
        }
        return;
    case TA_VP_STATUS:
        s->have_status = 1;
        s->status = p->word;
        s->status_rx_us = now;
        return;
    case TA_VP_CLOCK:
        tie_clock(s, unit_time(s, p->stamp), p->ref_us);
        return;
    case TA_VP_UNUSED:
        return;
    default:
        break;
    }
    if (!s->grp_open) {
        open_group(s, now);     /* its opener was missed: incomplete when it closes */
    }
    if (s->grp_have & bit) {
        ++b->count.duplicates;
        return;
    }
    s->grp_have = (uint16_t)(s->grp_have | bit);
    switch (p->kind) {
    case TA_VP_ATT: memcpy(s->grp_att, p->v, sizeof s->grp_att); break;
    case TA_VP_VEL: memcpy(s->grp_vel, p->v, sizeof s->grp_vel); break;
    case TA_VP_POS: s->grp_pos[0] = p->v[0]; s->grp_pos[1] = p->v[1]; break;
    default: s->grp_alt = p->v[0]; break;
    }
    if ((s->grp_have & (GRP_STAMP | GRP_CORE | GRP_POS)) == (GRP_STAMP | GRP_CORE | GRP_POS)) {
        close_group(b, ins, now);
    }
}

static void expire_vendor(ta_bus *b, int64_t now)
{
    int ins;
    for (ins = 0; ins < 2; ++ins) {
        if (b->ins[ins].grp_open &&
            now - b->ins[ins].grp_rx_us > (int64_t)b->cfg.epoch_timeout_us) {
            close_group(b, ins, now);
        }
    }
}

/* A frame of a vendor INS: 1 taken (or counted), 0 not this INS's. */
static int take_vendor_frame(ta_bus *b, int ins, const ta_can_frame *fr, int64_t now)
{
    ta_vendor_part p;
    int r;
    if (fr->id < b->cfg.id_offset[ins]) {
        return 0;
    }
    r = ta_vendor_decode(b->cfg.profile[ins], fr->id - b->cfg.id_offset[ins], fr->data,
                         fr->len, &p);
    if (r == 0) {
        return 0;
    }
    if (r == -1 || (fr->flags & (TA_CAN_FD | TA_CAN_RTR))) {
        ++b->count.wrong_layout;
    } else if (r == -2) {
        ++b->count.out_of_range;
    } else {
        take_vendor(b, ins, &p, now);
    }
    return 1;
}

static void take_frame(ta_bus *b, const ta_can_frame *fr, int64_t now)
{
    const int ext = (fr->flags & TA_CAN_EXT) != 0;
    ta_ins_part p;
    ta_bus_slot *sl;
    int ins = -1, msg = 0, i;
    if (!(fr->flags & TA_CAN_ERR) && ext == (b->cfg.extended != 0)) {
        for (i = 0; i < 2; ++i) {
            const uint32_t base = b->cfg.ins_base[i] + b->cfg.id_offset[i];
            if (b->cfg.profile[i] == TA_PROFILE_IMU) {
                if (fr->id == base + TA_IMU_MSG_A || fr->id == base + TA_IMU_MSG_B) {
                    if (fr->len != 8 || (fr->flags & (TA_CAN_FD | TA_CAN_RTR))) {
                        ++b->count.wrong_layout;
                    } else {
                        take_imu(b, (int)(fr->id - base), fr, now);
                    }
                    return;
                }
            } else if (b->cfg.profile[i] != TA_PROFILE_TWINALIGN) {
                if (take_vendor_frame(b, i, fr, now)) {
                    return;
                }
            } else if (fr->id >= base && fr->id - base < TA_BUS_MSGS) {
                ins = i;
                msg = (int)(fr->id - base);
            }
        }
    }
    if (ins < 0) {
        ++b->count.foreign;
        return;
    }
    if (fr->len != 8 || (fr->flags & (TA_CAN_FD | TA_CAN_RTR))) {
        ++b->count.wrong_layout;
        return;
    }
    if (ta_codec_decode_ins(msg, fr->data, &p) != 0) {
        ++b->count.out_of_range;
        return;
    }
    sl = slot_for(b, ins, p.counter, now);
    if (sl == NULL) {
        return;
    }
    if (sl->have & (1u << msg)) {
        ++b->count.duplicates;
        return;
    }
    sl->have = (uint8_t)(sl->have | (1u << msg));
    switch (msg) {
    case TA_MSG_TIME:
        sl->tag = p.tag;
        sl->flags = p.flags;
        sl->need = (uint8_t)(NEED_CORE | ((p.flags & TA_VALID_POS) ? NEED_POS : 0u));
        break;
    case TA_MSG_ATTITUDE: sl->att[0] = p.v[0]; sl->att[1] = p.v[1]; break;
    case TA_MSG_ROLL_VEL_E: sl->att[2] = p.v[0]; sl->vel[0] = p.v[1]; break;
    case TA_MSG_VEL_NU: sl->vel[1] = p.v[0]; sl->vel[2] = p.v[1]; break;
    case TA_MSG_LAT_ALT: sl->lat = p.v[0]; sl->alt = p.v[1]; break;
    default: sl->lon = p.v[0]; break;
    }
    if (sl->state == SLOT_OPEN && (sl->have & sl->need) == sl->need) {
        sl->state = SLOT_WAITING;
        flush(b, ins, now);
    }
}

/* ---- outputs ---------------------------------------------------------------------------- */

static int put(ta_bus *b, int msg, const ta_out_values *v, ta_can_frame *out)
{
    out->id = b->cfg.out_base + (uint32_t)msg;
    out->len = 8;
    out->flags = b->cfg.extended ? TA_CAN_EXT : 0u;
    memset(out->data, 0, sizeof out->data);
    b->count.encode_clamped += (uint32_t)ta_codec_encode_out(msg, v, b->rolling[msg], out->data);
    b->rolling[msg] = (uint8_t)((b->rolling[msg] + 1u) & 0x0Fu);
    ++b->count.outputs;
    return 1;
}

static int64_t next_time(int64_t due, uint32_t period, int64_t now)
{
    due += (int64_t)period;
    return due <= now ? now + (int64_t)period : due;
}

static int emit(ta_bus *b, int64_t now, ta_can_frame *out)
{
    ta_out_values v;
    ta_estimate est;
    int n = 0;
    /* due on the INS time line, or (no epochs stepping: a stream silent) to hold the estimate
     * on the bus, out_period_us of receive time after the last group (1.5 periods after one of
     * the INS time line, so that receive jitter never doubles a group) */
    const int initialised = b->tx != NULL ? b->tx->count.fused > 0 : ta_initialised(&b->filter);
    const int due_out = b->cfg.out_period_us > 0 && initialised &&
                        (b->out_pending || now >= b->next_out_us);
    const unsigned both = (ta_bus_alive(b, 0) ? 1u : 0u) | (ta_bus_alive(b, 1) ? 2u : 0u);
    /* both streams alive, yet nothing paired for the slower one's allowed silence: their time
     * tags do not meet (different time bases, a jump of one clock); the estimate is held and
     * the status says so */
    unsigned unpaired = 0;
    unsigned alive;
    if (both != 3u) {
        b->both_alive_since_us = now;
    } else {
        const int64_t since = b->have_paired && b->last_pair_rx_us > b->both_alive_since_us
                                  ? b->last_pair_rx_us
                                  : b->both_alive_since_us;
        const int64_t a0 = silence_allowed(b, &b->ins[0]), a1 = silence_allowed(b, &b->ins[1]);
        unpaired = now - since > (a0 > a1 ? a0 : a1) ? 4u : 0u;
    }
    alive = both | unpaired;
    /* a stream lost or back is news: the status goes out at once, not at the next second */
    const int due_status = b->cfg.status_period_us > 0 &&
                           (now >= b->next_status_us || (b->have_status && alive != b->alive_sent));
    if (!due_out && !due_status) {
        return 0;
    }
    if (b->tx != NULL) {
        (void)ta_tx_estimate(b->tx, &est);
        est.count.used = b->tx->count.fused;
        est.count.gated = b->tx->count.gated;
        est.count.rejected_input = b->tx->count.rejected;
    } else {
        ta_get_estimate(&b->filter, &est);
    }
    memset(&v, 0, sizeof v);
    memcpy(v.angle, est.angle, sizeof v.angle);
    memcpy(v.sigma, est.sigma, sizeof v.sigma);
    v.t_us = est.t_us;
    v.flags = est.flags;
    v.time_offset = est.time_offset;
    v.sigma_time_offset = est.sigma_time_offset;
    memcpy(v.lever, est.lever, sizeof v.lever);
    memcpy(v.sigma_lever, est.sigma_lever, sizeof v.sigma_lever);
    v.time_estimated = b->tx != NULL ? b->tx->cfg.time_offset_sigma_ms > 0
                                     : ta_filter_config(&b->filter)->time_offset_sigma_ms > 0;
    v.lever_estimated = b->tx != NULL ? b->tx->cfg.lever_sigma_m > 0
                                      : ta_filter_config(&b->filter)->lever_sigma_m > 0;
    if (due_out) {
        n += put(b, TA_OUT_ESTIMATE, &v, out + n);
        n += put(b, TA_OUT_ESTIMATE_PSI, &v, out + n);
        n += put(b, TA_OUT_SIGMA, &v, out + n);
        if (b->tx != NULL ? ta_tx_attitude(b->tx, &v.comp[2], &v.comp[1], &v.comp[0]) == TA_OK
                          : (b->have_comp && ta_compensate(&b->filter, &b->comp_ins2, &v.comp[2],
                                                           &v.comp[1], &v.comp[0]) == TA_OK)) {
            n += put(b, TA_OUT_COMP_ATTITUDE, &v, out + n);
            n += put(b, TA_OUT_COMP_ROLL, &v, out + n);
        }
        n += put(b, TA_OUT_TIMING, &v, out + n);
        n += put(b, TA_OUT_LEVER, &v, out + n);
        n += put(b, TA_OUT_LEVER_SIGMA, &v, out + n);
        b->next_out_us = now + (int64_t)b->cfg.out_period_us +
                         (b->out_pending ? (int64_t)(b->cfg.out_period_us / 2) : 0);
        b->out_pending = 0;
    }
    if (due_status) {
        v.ins_alive[0] = (alive & 1u) != 0;
        v.ins_alive[1] = (alive & 2u) != 0;
        v.unpaired = (alive & 4u) != 0;
        b->alive_sent = alive;
        b->have_status = 1;
        v.model = ta_filter_config(&b->filter)->model == TA_MODEL_PAPER;
        v.epochs = est.count.used;
        v.rejected = est.count.gated + est.count.rejected_input;
        v.latency_us = b->worst_latency_us;
        v.host_flags = b->host_flags;
        n += put(b, TA_OUT_STATUS, &v, out + n);
        b->host_flags &= TA_BUS_HOST_RESUMED;
        b->worst_latency_us = 0;
        if (now >= b->next_status_us) { /* a status for news keeps the 1 Hz schedule */
            b->next_status_us = next_time(b->next_status_us, b->cfg.status_period_us, now);
        }
    }
    return n;
}

static int64_t clock_advance(ta_bus *b, int64_t rx_us)
{
    if (!b->have_rx) {
        b->have_rx = 1;
        b->last_rx_us = rx_us;
        b->next_out_us = rx_us;
        b->next_status_us = rx_us;
    } else if (rx_us > b->last_rx_us) {
        b->last_rx_us = rx_us;
    }
    return b->last_rx_us;
}

int ta_bus_on_frame(ta_bus *b, const ta_can_frame *frame, int64_t rx_us, ta_can_frame *out)
{
    int64_t now;
    if (b == NULL || frame == NULL || out == NULL) {
        return -1;
    }
    now = clock_advance(b, rx_us);
    ++b->count.frames;
    expire(b, now);
    expire_vendor(b, now);
    take_frame(b, frame, now);
    return emit(b, now, out);
}

int ta_bus_poll(ta_bus *b, int64_t rx_us, ta_can_frame *out)
{
    int64_t now;
    if (b == NULL || out == NULL) {
        return -1;
    }
    now = clock_advance(b, rx_us);
    expire(b, now);
    expire_vendor(b, now);
    return emit(b, now, out);
}
