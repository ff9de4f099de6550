/* Transfer alignment on the bus (ta_bus_attach_transfer): IMU2_A/IMU2_B pairs assembled into
 * the slave's samples and fed with INS1's records to the transfer filter. Only this file of the
 * bus layer calls the transfer filter: a firmware that never attaches it does not link it. */
#include "bus/bus_internal.h"
#include "bus/can_codec.h"
#include "twinalign/transfer.h"

/* Transfer alignment: a record fused since `fused` puts the estimate on the INS time line. */
static void after_tx(ta_bus *b, uint32_t fused)
{
    if (b->tx->count.fused != fused) {
        b->have_paired = 1;
        b->last_pair_rx_us = b->last_rx_us;
        ++b->count.paired;
        ta_bus_schedule(b, b->tx->t_fused_us);
    }
}

/* An IMU2_A or IMU2_B frame (transfer alignment): A opens a sample, B with A's counter
 * completes it; the full time tag is the one nearest the last sample's, or INS1's. */
static void imu(ta_bus *b, int msg, const ta_can_frame *fr, int64_t now)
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
        if (!have_ref) {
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
        ta_bus_heard(b, s, now);
        after_tx(b, fused);
    }
}

/* INS1's record to the slave's filter; a record fused puts the estimate on the time line. */
static void master(ta_bus *b, int64_t t, const ta_ins_sample *e)
{
    const uint32_t fused = b->tx->count.fused;
    if (ta_tx_master(b->tx, t, e) < 0) {
        ++b->count.step_errors;
    }
    after_tx(b, fused);
}

static void estimate(const ta_bus *b, ta_estimate *est)
{
    (void)ta_tx_estimate(b->tx, est);
}

static ta_status attitude(const ta_bus *b, ta_real *roll, ta_real *pitch, ta_real *heading)
{
    return ta_tx_attitude(b->tx, roll, pitch, heading);
}

static const struct ta_bus_tx_plug_s plug = {imu, master, estimate, attitude};

ta_status ta_bus_attach_transfer(ta_bus *b, ta_tx *tx, const ta_tx_config *cfg)
{
    if (b == NULL || tx == NULL || cfg == NULL || b->cfg.profile[1] != TA_PROFILE_IMU ||
        ta_tx_init(tx, cfg) != TA_OK) {
        return TA_ERR_ARG;
    }
    b->tx = tx;
    b->tx_plug = &plug;
    return TA_OK;
}
