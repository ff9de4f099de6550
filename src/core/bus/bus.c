/* The bus layer (twinalign/bus.h): configuration, the receive clock, the streams' liveness,
 * and each frame routed to the part of the layer that takes it (bus_internal.h). */
#include <string.h>

#include "twinalign/bus.h"

#include "bus/bus_internal.h"
#include "filter/filter_internal.h"
#include "settings/settings.h"
#include "twinalign/keys.h"
#include "vendor/vendor.h"

void ta_bus_config_default(ta_bus_config *c)
{
    if (c == NULL) {
        return;
    }
    memset(c, 0, sizeof *c);
    ta_keys_default(&ta_bus_keys, c);
}

ta_status ta_bus_init(ta_bus *b, const ta_bus_config *cfg, const ta_config *fcfg)
{
    ta_status st;
    if (b == NULL || cfg == NULL || fcfg == NULL || !ta_bus_config_valid(cfg)) {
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

/* How long INS s may be silent and still be alive: stream_timeout_us, or three of its own
 * epoch periods for a stream slower than that (a 10 Hz master would read silent between its
 * epochs otherwise). */
int64_t ta_bus_silence_allowed(const ta_bus *b, const ta_bus_ins *s)
{
    const int64_t own = 3 * s->period_us, cfg = (int64_t)b->cfg.stream_timeout_us;
    return own > cfg ? own : cfg;
}

/* A complete epoch of INS s received at now: alive, and its period followed (1/8 of each
 * interval's change; an interval beyond four allowed silences is an outage, not the rate). */
void ta_bus_heard(const ta_bus *b, ta_bus_ins *s, int64_t now)
{
    if (s->alive) {
        const int64_t d = now - s->last_rx_us;
        if (d > 0 && d <= 4 * ta_bus_silence_allowed(b, s)) {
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
    return s->alive && b->last_rx_us - s->last_rx_us <= ta_bus_silence_allowed(b, s);
}

/* Route a frame to its INS: the transfer filter's IMU samples, a vendor's decoder, the
 * contract's assembly; anything else is foreign. */
static void take_frame(ta_bus *b, const ta_can_frame *fr, int64_t now)
{
    const int ext = (fr->flags & TA_CAN_EXT) != 0;
    int i;
    if ((fr->flags & TA_CAN_ERR) || ext != (b->cfg.extended != 0)) {
        ++b->count.foreign;
        return;
    }
    for (i = 0; i < 2; ++i) {
        const uint32_t base = b->cfg.ins_base[i] + b->cfg.id_offset[i];
        if (b->cfg.profile[i] == TA_PROFILE_IMU) {
            if (fr->id == base + TA_IMU_MSG_A || fr->id == base + TA_IMU_MSG_B) {
                if (b->tx_plug == NULL) {
                    ++b->count.unattached;
                } else if (fr->len != 8 || (fr->flags & (TA_CAN_FD | TA_CAN_RTR))) {
                    ++b->count.wrong_layout;
                } else {
                    b->tx_plug->imu(b, (int)(fr->id - base), fr, now);
                }
                return;
            }
        } else if (b->cfg.profile[i] != TA_PROFILE_TWINALIGN) {
            if (b->vendor[i] != NULL && b->groups != NULL) {   /* attached together */
                if (b->groups->take(b, i, fr, now)) {
                    return;
                }
            } else {
                uint32_t lo, hi;
                ta_vendor_ids(b->cfg.profile[i], &lo, &hi);
                if (fr->id >= lo + b->cfg.id_offset[i] && fr->id <= hi + b->cfg.id_offset[i]) {
                    ++b->count.unattached;
                    return;
                }
            }
        } else if (fr->id >= base && fr->id - base < TA_BUS_MSGS) {
            ta_bus_take_contract(b, i, (int)(fr->id - base), fr, now);
            return;
        }
    }
    ++b->count.foreign;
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
    ta_bus_expire(b, now);
    if (b->groups != NULL) {
        b->groups->expire(b, now);
    }
    take_frame(b, frame, now);
    return ta_bus_emit(b, now, out);
}

int ta_bus_poll(ta_bus *b, int64_t rx_us, ta_can_frame *out)
{
    int64_t now;
    if (b == NULL || out == NULL) {
        return -1;
    }
    now = clock_advance(b, rx_us);
    ta_bus_expire(b, now);
    if (b->groups != NULL) {
        b->groups->expire(b, now);
    }
    return ta_bus_emit(b, now, out);
}
