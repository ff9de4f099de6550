/* twinalignd's status: the filter steps noticed, and the status lines of its log. */
#include <stdio.h>

#include "daemon.h"
#include "log.h"

/* What the change test (ta_get_changes, ta_tx_get_changes) decided since the last tick, told once each: the data jumping (the mounting
 * re-opened), a change of INS2's mounting found (the angles before), its new value
 * re-converged (before and after), a jump of a solution absorbed. */
void daemon_log_changes(void)
{
    const ta_change_watch *w = D.bus.tx != NULL ? &D.tx.chg : &D.bus.filter.chg;
    const uint32_t mount_changes = D.bus.tx != NULL ? D.tx.count.mount_changes
                                                    : D.bus.filter.count.mount_changes;
    const uint32_t ins_jumps = D.bus.tx != NULL ? D.tx.count.ins_jumps : D.bus.filter.count.ins_jumps;
    static uint32_t state, found, settled, jumps;
    static int primed;
    ta_change c;
    const int have = D.bus.tx != NULL ? ta_tx_get_changes(&D.tx, &c, 1)
                                      : ta_get_changes(&D.bus.filter, &c, 1);
    const double k = ARCSEC_PER_RAD;
    if (!primed) {        /* what a resumed state held is told by the resume line, not again */
        primed = 1;
        state = w->state;
        found = mount_changes;
        jumps = ins_jumps;
        settled = have && !c.reconverged ? w->n - 1 : w->n;
    }
    if (w->state == 1 && state == 0) {
        ta_log(TA_LOG_WARNING, "the data jumped at %.3f s: re-estimating INS2's mounting until "
               "the data tell a moved mounting from a jump of an INS's solution (not converged "
               "meanwhile); calibrated before: dtheta %.2f dgamma %.2f dpsi %.2f arcsec",
               (double)w->t_us * 1e-6, (double)w->angle[0] * k,
               (double)w->angle[1] * k, (double)w->angle[2] * k);
    }
    if (mount_changes != found && have) {
        ta_log(TA_LOG_WARNING, "INS2's MOUNTING CHANGED at %.3f s (found at %.3f s): it was dtheta "
               "%.2f dgamma %.2f dpsi %.2f arcsec, lever arm %.3f %.3f %.3f m; estimating the "
               "new one", (double)c.t_us * 1e-6, (double)c.t_found_us * 1e-6,
               (double)c.before[0] * k, (double)c.before[1] * k, (double)c.before[2] * k,
               (double)c.lever_before[0], (double)c.lever_before[1], (double)c.lever_before[2]);
    }
    if (have && c.reconverged && settled != w->n) {
        ta_log(TA_LOG_NOTICE, "INS2's new mounting re-converged: dtheta %.2f dgamma %.2f dpsi %.2f "
               "arcsec, lever arm %.3f %.3f %.3f m (before: %.2f %.2f %.2f arcsec, %.3f %.3f %.3f "
               "m)", (double)c.after[0] * k, (double)c.after[1] * k, (double)c.after[2] * k,
               (double)c.lever_after[0], (double)c.lever_after[1], (double)c.lever_after[2],
               (double)c.before[0] * k, (double)c.before[1] * k, (double)c.before[2] * k,
               (double)c.lever_before[0], (double)c.lever_before[1], (double)c.lever_before[2]);
        settled = w->n;
    }
    if (ins_jumps != jumps) {
        ta_log(TA_LOG_NOTICE, "a jump of an INS's solution at %.3f s absorbed: INS2's mounting "
               "held (%lu so far)", (double)w->t_us * 1e-6, (unsigned long)ins_jumps);
    }
    if (w->state == 0 && state == 1 && ins_jumps == jumps &&
        mount_changes == found) {
        ta_log(TA_LOG_NOTICE, "INS2's mounting confirmed after the new time line");
    }
    state = w->state;
    found = mount_changes;
    jumps = ins_jumps;
}

/* The guide's words for an operator: the manoeuvre asked, what each angle lacks. */
void daemon_log_guidance(int64_t now)
{
    static const char *const axis[3] = {"dtheta", "dgamma", "dpsi"};
    static uint32_t last_next = TA_MAN_NONE;
    static int told;
    static int64_t next_look;
    char what[256];
    size_t n = 0;
    ta_guidance g;
    ta_estimate e;
    int i;
    if (D.bus.guide == NULL || now < next_look) {
        return;
    }
    next_look = now + 1000000;
    ta_get_estimate(&D.bus.filter, &e);
    if (ta_guide_get(&D.guide, e.flags, &g) != TA_OK || g.cycles == 0 ||
        (told && g.next == last_next)) {
        return;
    }
    told = 1;
    last_next = g.next;
    what[0] = '\0';
    for (i = 0; i < 3 && n < sizeof what; ++i) {
        const int k = g.eta_s[i] == 0   ? snprintf(what + n, sizeof what - n, "; %s converged", axis[i])
                      : g.eta_s[i] < 0  ? snprintf(what + n, sizeof what - n,
                                                   "; %s: %s (never at the recent motion)", axis[i],
                                                   ta_manoeuvre_name(g.best[i]))
                                        : snprintf(what + n, sizeof what - n,
                                                   "; %s: %s (about %.0f s at the recent motion)",
                                                   axis[i], ta_manoeuvre_name(g.best[i]),
                                                   (double)g.eta_s[i]);
        n += k > 0 ? (size_t)k : 0;
    }
    ta_log(TA_LOG_NOTICE, "guidance: next %s%s", ta_manoeuvre_name(g.next), what);
}

void daemon_on_step(void *user, const ta_filter *f, const ta_epoch *e, ta_status st)
{
    (void)user;
    (void)e;
    (void)st;
    (void)f;
    D.stepped = 1;
}

/* The consistency monitor's word for a status line: what an operator must read first. */
static const char *consistency(uint32_t flags)
{
    return (flags & TA_FLAG_UNORIENTED) ? "UNORIENTED (the slave's orientation not yet found)"
           : (flags & TA_FLAG_CHANGE_PENDING) ? "CHANGE PENDING (the data jumped: mounting re-estimated)"
           : (flags & TA_FLAG_MOUNT_CHANGED) ? "MOUNT CHANGED (the new mounting not re-converged)"
           : (flags & TA_FLAG_INCONSISTENT) ? "INCONSISTENT (data disagree with the sigmas)"
           : (flags & TA_FLAG_GATED)      ? "consistent, over 10 % gated"
                                          : "consistent";
}

static double gated_pct(uint32_t gated, uint32_t updates)
{
    return updates > 0 ? 100.0 * gated / updates : 0.0;
}

static const char *next_manoeuvre(uint32_t flags)
{
    ta_guidance g;
    return D.bus.guide != NULL && ta_guide_get(&D.guide, flags, &g) == TA_OK && g.cycles > 0
               ? ta_manoeuvre_name(g.next) : "not yet known";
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
               "%.2f, converged %u, %s, %s (NIS %.2f %.2f, gated %.1f %% of %lu updates, noise %.4f m/s %.1f arcsec; mount changes %lu, jumps %lu); INS1 %s, IMU %s; frames %lu (foreign %lu, wrong layout "
               "%lu); INS1 epochs %lu, IMU samples %lu (incomplete %lu, no clock %lu, late %lu); "
               "fused %lu, too old %lu, gated %lu, rejected %lu, gaps %lu, restarts %lu; missed "
               "%lu, overruns %lu; output frames lost %lu; time offset %.3f ms (sigma %.3f)",
               head, (double)e.angle[0] * ARCSEC_PER_RAD, (double)e.angle[1] * ARCSEC_PER_RAD,
               (double)e.angle[2] * ARCSEC_PER_RAD, (double)e.sigma[0] * ARCSEC_PER_RAD,
               (double)e.sigma[1] * ARCSEC_PER_RAD, (double)e.sigma[2] * ARCSEC_PER_RAD,
               e.flags & 7u, (e.flags & TA_FLAG_HEALTHY) ? "healthy" : "NOT healthy",
               consistency(e.flags), (double)e.nis[0], (double)e.nis[1],
               gated_pct(x->gated, x->updates), (unsigned long)x->updates, (double)e.noise[0],
               (double)e.noise[1] * ARCSEC_PER_RAD, (unsigned long)x->mount_changes,
               (unsigned long)x->ins_jumps,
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
           "(NIS %.2f %.2f, gated %.1f %% of %lu updates, noise %.4f m/s %.1f arcsec; mount "
           "changes %lu, jumps %lu); "
           "INS1 %s, INS2 %s; frames %lu (foreign %lu, wrong layout %lu, out of range %lu, "
           "duplicates %lu); epochs %lu/%lu, incomplete %lu, invalid %lu, late %lu, paired %lu, "
           "unpaired %lu, clock restarts %lu, no clock %lu; steps %lu, gated %lu, rejected %lu; missed %lu, "
           "overruns %lu, worst latency %u us; error frames %lu, reconnects %lu, saves %lu; "
           "output frames lost %lu, send errors %lu; time offset %.3f ms (sigma %.3f), lever arm "
           "%.3f %.3f %.3f m (sigma %.3f %.3f %.3f); next manoeuvre %s",
           head, (double)e.angle[0] * ARCSEC_PER_RAD, (double)e.angle[1] * ARCSEC_PER_RAD,
           (double)e.angle[2] * ARCSEC_PER_RAD, (double)e.sigma[0] * ARCSEC_PER_RAD,
           (double)e.sigma[1] * ARCSEC_PER_RAD, (double)e.sigma[2] * ARCSEC_PER_RAD,
           e.flags & 7u, (e.flags & TA_FLAG_HEALTHY) ? "healthy" : "NOT healthy",
           consistency(e.flags), (double)e.nis[0], (double)e.nis[1],
           gated_pct(e.count.gated, e.count.updates), (unsigned long)e.count.updates,
           (double)e.noise[0], (double)e.noise[1] * ARCSEC_PER_RAD,
           (unsigned long)e.count.mount_changes, (unsigned long)e.count.ins_jumps,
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
           (double)e.sigma_lever[2], next_manoeuvre(e.flags));
}
