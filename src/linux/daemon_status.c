/* twinalignd's status: the filter steps noticed, and the status lines of its log. */
#include <stdio.h>

#include "daemon.h"
#include "log.h"

void daemon_on_step(void *user, const ta_filter *f, const ta_epoch *e, ta_status st)
{
    (void)user;
    (void)f;
    (void)e;
    (void)st;
    D.stepped = 1;
}

/* The consistency monitor's word for a status line: what an operator must read first. */
static const char *consistency(uint32_t flags)
{
    return (flags & TA_FLAG_INCONSISTENT) ? "INCONSISTENT (data disagree with the sigmas)"
           : (flags & TA_FLAG_GATED)      ? "consistent, over 10 % gated"
                                          : "consistent";
}

static double gated_pct(uint32_t gated, uint32_t updates)
{
    return updates > 0 ? 100.0 * gated / updates : 0.0;
}

void daemon_log_status(const char *head)
{
    ta_estimate e;
    const ta_bus_counters *c = &D.bus.count;
    if (D.bus.tx != NULL) {
        const ta_tx_counters *x = &D.tx.count;
        (void)ta_tx_estimate(&D.tx, &e);
        ta_log(TA_LOG_INFO,
               "%s: transfer alignment: dtheta %.2f dgamma %.2f dpsi %.2f arcsec, sigma %.2f %.2f "
               "%.2f, converged %u, %s, %s (NIS %.2f %.2f, gated %.1f %% of %lu updates, noise %.4f m/s %.1f arcsec); INS1 %s, IMU %s; frames %lu (foreign %lu, wrong layout "
               "%lu); INS1 epochs %lu, IMU samples %lu (incomplete %lu, no clock %lu, late %lu); "
               "fused %lu, too old %lu, gated %lu, rejected %lu, gaps %lu, restarts %lu; missed "
               "%lu, overruns %lu; output frames lost %lu; time offset %.3f ms (sigma %.3f)",
               head, (double)e.angle[0] * ARCSEC_PER_RAD, (double)e.angle[1] * ARCSEC_PER_RAD,
               (double)e.angle[2] * ARCSEC_PER_RAD, (double)e.sigma[0] * ARCSEC_PER_RAD,
               (double)e.sigma[1] * ARCSEC_PER_RAD, (double)e.sigma[2] * ARCSEC_PER_RAD,
               e.flags & 7u, (e.flags & TA_FLAG_HEALTHY) ? "healthy" : "NOT healthy",
               consistency(e.flags), (double)e.nis[0], (double)e.nis[1],
               gated_pct(x->gated, x->updates), (unsigned long)x->updates, (double)e.noise[0],
               (double)e.noise[1] * ARCSEC_PER_RAD,
               ta_bus_alive(&D.bus, 0) ? "alive" : "silent",
               ta_bus_alive(&D.bus, 1) ? "alive" : "silent", (unsigned long)c->frames,
               (unsigned long)c->foreign, (unsigned long)c->wrong_layout,
               (unsigned long)c->epochs[0], (unsigned long)c->epochs[1],
               (unsigned long)c->incomplete, (unsigned long)c->no_clock, (unsigned long)c->late,
               (unsigned long)x->fused, (unsigned long)x->too_old, (unsigned long)x->gated,
               (unsigned long)x->rejected, (unsigned long)x->gaps, (unsigned long)x->restarts,
               D.missed, D.overruns, D.tx_lost, (double)e.time_offset * 1e3,
               (double)e.sigma_time_offset * 1e3);
        return;
    }
    ta_get_estimate(&D.bus.filter, &e);
    ta_log(TA_LOG_INFO,
           "%s: dtheta %.2f dgamma %.2f dpsi %.2f arcsec, sigma %.2f %.2f %.2f, converged %u, %s, %s "
           "(NIS %.2f %.2f, gated %.1f %% of %lu updates, noise %.4f m/s %.1f arcsec); "
           "INS1 %s, INS2 %s; frames %lu (foreign %lu, wrong layout %lu, out of range %lu, "
           "duplicates %lu); epochs %lu/%lu, incomplete %lu, invalid %lu, late %lu, paired %lu, "
           "unpaired %lu, clock restarts %lu, no clock %lu; steps %lu, gated %lu, rejected %lu; missed %lu, "
           "overruns %lu, worst latency %u us; error frames %lu, reconnects %lu, saves %lu; "
           "output frames lost %lu, send errors %lu; time offset %.3f ms (sigma %.3f), lever arm "
           "%.3f %.3f %.3f m (sigma %.3f %.3f %.3f)",
           head, (double)e.angle[0] * ARCSEC_PER_RAD, (double)e.angle[1] * ARCSEC_PER_RAD,
           (double)e.angle[2] * ARCSEC_PER_RAD, (double)e.sigma[0] * ARCSEC_PER_RAD,
           (double)e.sigma[1] * ARCSEC_PER_RAD, (double)e.sigma[2] * ARCSEC_PER_RAD,
           e.flags & 7u, (e.flags & TA_FLAG_HEALTHY) ? "healthy" : "NOT healthy",
           consistency(e.flags), (double)e.nis[0], (double)e.nis[1],
           gated_pct(e.count.gated, e.count.updates), (unsigned long)e.count.updates,
           (double)e.noise[0], (double)e.noise[1] * ARCSEC_PER_RAD,
           ta_bus_alive(&D.bus, 0) ? "alive" : "silent", ta_bus_alive(&D.bus, 1) ? "alive" : "silent",
           (unsigned long)c->frames, (unsigned long)c->foreign, (unsigned long)c->wrong_layout,
           (unsigned long)c->out_of_range, (unsigned long)c->duplicates,
           (unsigned long)c->epochs[0], (unsigned long)c->epochs[1], (unsigned long)c->incomplete,
           (unsigned long)c->invalid, (unsigned long)c->late, (unsigned long)c->paired,
           (unsigned long)c->unpaired, (unsigned long)c->clock_restarts,
           (unsigned long)c->no_clock, (unsigned long)e.count.used, (unsigned long)e.count.gated,
           (unsigned long)e.count.rejected_input, D.missed, D.overruns,
           (unsigned)D.worst_latency_us, D.error_frames, D.reconnects > 0 ? D.reconnects - 1 : 0,
           D.saves, D.tx_lost, D.tx_errors, (double)e.time_offset * 1e3,
           (double)e.sigma_time_offset * 1e3, (double)e.lever[0], (double)e.lever[1],
           (double)e.lever[2], (double)e.sigma_lever[0], (double)e.sigma_lever[1],
           (double)e.sigma_lever[2]);
}
