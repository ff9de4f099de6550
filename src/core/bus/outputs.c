/* The frames out (twinalign/bus.h "Outputs"): the estimate group on the INS time line, held on
 * the bus by receive time while no epoch steps; the status at 1 Hz and at once on news. */
#include <string.h>

#include "bus/bus_internal.h"
#include "bus/can_codec.h"
#include "filter/filter_internal.h"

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

int ta_bus_emit(ta_bus *b, int64_t now, ta_can_frame *out)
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
        const int64_t a0 = ta_bus_silence_allowed(b, &b->ins[0]),
                      a1 = ta_bus_silence_allowed(b, &b->ins[1]);
        unpaired = now - since > (a0 > a1 ? a0 : a1) ? 4u : 0u;
    }
    alive = both | unpaired;
    /* a stream lost or back is news: the status goes out at once, not at the next second */
    const int due_status = b->cfg.status_period_us > 0 &&
                           (now >= b->next_status_us || (b->have_status && alive != b->alive_sent));
    if (!due_out && !due_status) {
        return 0;
    }
    if (b->tx_plug != NULL) {
        b->tx_plug->estimate(b, &est);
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
    v.mount_changes = est.count.mount_changes;
    v.ins_jumps = est.count.ins_jumps;
    v.time_estimated = b->tx != NULL ? b->tx->cfg.time_offset_sigma_ms > 0
                                     : ta_filter_config(&b->filter)->time_offset_sigma_ms > 0;
    v.lever_estimated = b->tx != NULL ? b->tx->cfg.lever_sigma_m > 0
                                      : ta_filter_config(&b->filter)->lever_sigma_m > 0;
    if (due_out) {
        n += put(b, TA_OUT_ESTIMATE, &v, out + n);
        n += put(b, TA_OUT_ESTIMATE_PSI, &v, out + n);
        n += put(b, TA_OUT_SIGMA, &v, out + n);
        if (b->tx_plug != NULL
                ? b->tx_plug->attitude(b, &v.comp[2], &v.comp[1], &v.comp[0]) == TA_OK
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
        if (b->guide_plug != NULL) {
            b->guide_plug->values(b, v.flags, &v.next_manoeuvre, &v.guidance_valid, v.eta);
            n += put(b, TA_OUT_GUIDANCE, &v, out + n);
        }
        b->host_flags &= TA_BUS_HOST_RESUMED;
        b->worst_latency_us = 0;
        if (now >= b->next_status_us) { /* a status for news keeps the 1 Hz schedule */
            b->next_status_us = next_time(b->next_status_us, b->cfg.status_period_us, now);
        }
    }
    return n;
}
