/* A vendor unit's output groups assembled into epochs, its clock carried to GPS time
 * (twinalign/bus.h "Vendor profiles"); the decoder is the one ta_bus_attach_vendor plugged in. */
#include <string.h>

#include "bus/bus_internal.h"
#include "vendor/vendor.h"

#define STAMP_JUMP_US 10000000     /* a vendor stamp this far ahead of the last: restarted too */
#define MAP_RESET_US 100000        /* a GPS tie this far from the last: the clock jumped */
#define MAP_GAIN_SHIFT 4           /* each GPS tie moves the clock map by 1/16 of its residual */

/*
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
    const ta_bus_vendor *v = b->vendor[ins];
    int64_t t;
    if (!s->grp_open) {
        return;
    }
    s->grp_open = 0;
    if ((s->grp_have & (GRP_STAMP | GRP_CORE)) != (GRP_STAMP | GRP_CORE)) {
        ++b->count.incomplete;
        return;
    }
    if (v->validity != NULL &&          /* a profile that reads a status waits for one */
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
    sl->flags = (uint8_t)(v->validity != NULL
                              ? v->validity(s->status)
                              : TA_NAV_READY | TA_VALID_ATT | TA_VALID_VEL | TA_VALID_POS);
    sl->need = (s->grp_have & GRP_POS) == GRP_POS && (sl->flags & TA_VALID_POS) ? NEED_POS : 0u;
    sl->tag = (uint64_t)t & TAG_MASK;
    memcpy(sl->att, s->grp_att, sizeof sl->att);
    memcpy(sl->vel, s->grp_vel, sizeof sl->vel);
    sl->lat = s->grp_pos[0];
    sl->lon = s->grp_pos[1];
    sl->alt = s->grp_alt;
    ta_bus_deliver(b, ins, sl, now);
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

static void groups_expire(ta_bus *b, int64_t now)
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
static int groups_take(ta_bus *b, int ins, const ta_can_frame *fr, int64_t now)
{
    ta_vendor_part p;
    int r;
    if (fr->id < b->cfg.id_offset[ins]) {
        return 0;
    }
    r = b->vendor[ins]->decode(fr->id - b->cfg.id_offset[ins], fr->data, fr->len, &p);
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

static const struct ta_bus_groups_plug_s plug = {groups_take, groups_expire};

ta_status ta_bus_attach_vendor(ta_bus *b, int ins, const ta_bus_vendor *v)
{
    if (b == NULL || v == NULL || ins < 0 || ins > 1 || b->cfg.profile[ins] != v->profile) {
        return TA_ERR_ARG;
    }
    b->vendor[ins] = v;
    b->groups = &plug;
    return TA_OK;
}
