/* twinalignd's state file: saved (written, fsync'ed, renamed) every save_every_s and at a
 * signal, resumed at start, checked before use (persist.h). */
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "daemon.h"
#include "log.h"
#include "persist.h"

/* Something was learnt: a fusion of the dual-INS filter, or of the transfer filter. */
int daemon_learnt(void)
{
    return D.bus.tx != NULL ? D.tx.count.fused > 0 : ta_initialised(&D.bus.filter);
}

/* Returns 1 saved, 0 nothing to save (no state file, nothing learnt yet), -1 failed. */
int daemon_save_state(const char *when)
{
    char err[512];
    if (D.o.state_file[0] == '\0' || !daemon_learnt()) {
        return 0; /* nothing learnt yet: keep whatever the file holds */
    }
    if ((D.bus.tx != NULL ? ta_tx_state_save(D.o.state_file, &D.tx, err, sizeof err)
                          : ta_state_save(D.o.state_file, &D.bus.filter, err, sizeof err)) != 0) {
        if (D.save_errors++ % 100 == 0) {
            ta_log(TA_LOG_ERR, "state not saved (%s): %s", when, err);
        }
        return -1;
    }
    ++D.saves;
    ta_log(TA_LOG_DEBUG, "state saved (%s) to %s", when, D.o.state_file);
    return 1;
}

/* The saved calibration, unless --reset: resumed on a new time line, or reported and ignored. */
void daemon_resume_state(int reset)
{
    char why[512];
    ta_estimate e;
    int got;
    if (reset) {
        ta_log(TA_LOG_NOTICE, "--reset: calibrating from scratch (%s will be overwritten)",
               D.o.state_file);
        return;
    }
    if (D.bus.tx != NULL) {   /* transfer alignment: its calibration; the slave starts anew */
        got = ta_tx_state_load(D.o.state_file, &D.s.tx, &D.tx, why, sizeof why);
        if (got > 0) {
            (void)ta_tx_estimate(&D.tx, &e);
        }
    } else {   /* compared with the configuration in effect: the bus adds a vendor's resolution */
        const ta_config in_effect = *ta_filter_config(&D.bus.filter);
        got = ta_state_load(D.o.state_file, &in_effect, &D.bus.filter, why, sizeof why);
        if (got > 0) {   /* the calibration as saved; the new time line then re-tests it */
            ta_get_estimate(&D.bus.filter, &e);
            (void)ta_rebase(&D.bus.filter);
            (void)ta_retest_mounting(&D.bus.filter);
        }
    }
    if (got > 0) {
        ta_bus_report(&D.bus, TA_BUS_HOST_RESUMED, 0);
        ta_log(TA_LOG_NOTICE, "resumed from %s: dtheta %.2f dgamma %.2f dpsi %.2f arcsec, "
               "sigma %.2f %.2f %.2f", D.o.state_file, (double)e.angle[0] * ARCSEC_PER_RAD,
               (double)e.angle[1] * ARCSEC_PER_RAD, (double)e.angle[2] * ARCSEC_PER_RAD,
               (double)e.sigma[0] * ARCSEC_PER_RAD, (double)e.sigma[1] * ARCSEC_PER_RAD,
               (double)e.sigma[2] * ARCSEC_PER_RAD);
    } else if (got == 0) {
        ta_log(TA_LOG_NOTICE, "no saved state at %s: calibrating from scratch", D.o.state_file);
    } else {
        ta_log(TA_LOG_WARNING, "state file %s ignored: %s; calibrating from scratch",
               D.o.state_file, why);
    }
}

/* A temporary left by a save that was killed half-way goes; then find out now, not at the
 * first save, whether the state can be written at all. */
void daemon_check_state_dir(void)
{
    char dir[1024], tmp[1100];
    const char *slash = strrchr(D.o.state_file, '/');
    snprintf(tmp, sizeof tmp, "%s.tmp", D.o.state_file);
    if (access(tmp, F_OK) == 0) {
        if (unlink(tmp) == 0) {
            ta_log(TA_LOG_NOTICE, "removed %s, left by a save that did not finish", tmp);
        } else {
            ta_log(TA_LOG_WARNING, "cannot remove %s (%s)", tmp, strerror(errno));
        }
    }
    if (access(D.o.state_file, F_OK) == 0) {
        return;
    }
    snprintf(dir, sizeof dir, "%.*s", slash == NULL ? 1 : (int)(slash - D.o.state_file),
             slash == NULL ? "." : (slash == D.o.state_file ? "/" : D.o.state_file));
    if (access(dir, W_OK) != 0) {
        ta_log(TA_LOG_ERR, "state directory %s not writable (%s): the calibration will "
               "not survive a restart (--state-file, or StateDirectory= in the unit)",
               dir, strerror(errno));
    }
}
