/* Transfer alignment's test of a jump in its data (math/change.h), as the dual-INS filter's
 * (filter/change.c): a lock-out of a calibrated filter (a second of records with an update
 * gated, or a window mostly gated or out of band: fusion.c) is a slave that turned on its
 * mounting, moved, or an INS1 whose solution jumped. The slave is kept (a turned slave's gyros
 * saw the turn: its attitude is still right, and a restart from INS1 would throw that away and
 * wait for manoeuvres to find it again); its attitude and velocity errors are re-opened with the
 * mounting and the lever arm (their priors), the calibration kept aside: a moved slave is found
 * and estimated anew (counted, kept); a jump of INS1's solution re-converges to the same
 * mounting, and the kept calibration is fused back in. A restored calibration is tested the
 * same way, quietly, at the slave's start. */
#include <string.h>

#include "filter/model.h"
#include "math/change.h"
#include "math/numeric.h"
#include "math/rotation.h"
#include "math/ud.h"
#include "transfer/transfer_internal.h"

static int lever_estimated(const ta_tx *f)
{
    return f->cfg.lever_sigma_m > 0;
}

/* The estimate now (ta_tx_estimate's angles and lever arm, without its flags: on the serving
 * stack), and whether it is usable and settled. */
static int values(const ta_tx *f, ta_watch_values *v, int *settled)
{
    ta_mat3 cm;
    ta_real psi, theta, gamma;
    int i;
    if (f->count.fused == 0) {
        return 0;
    }
    ta_quat_to_dcm(f->q_mis, &cm);
    ta_dcm_to_euler(&cm, &psi, &theta, &gamma);
    v->angle[0] = theta;
    v->angle[1] = gamma;
    v->angle[2] = psi;
    for (i = 0; i < 3; ++i) {
        const ta_real pm = ta_tx_var(f, TA_TX_MU + i), pl = ta_tx_var(f, TA_TX_LEV + i);
        v->sigma[i] = ta_sqrt(pm > 0 ? pm : 0);
        v->lever[i] = f->lever[i];
        v->sigma_lever[i] = lever_estimated(f) ? ta_sqrt(pl > 0 ? pl : 0) : 0;
        if (!ta_finite(v->angle[i]) || !ta_finite(v->sigma[i]) || !ta_finite(v->lever[i]) ||
            !ta_finite(v->sigma_lever[i])) {
            return 0;
        }
    }
    *settled = ta_watch_settled(v, f->cfg.converged_sigma_arcsec * TA_ARCSEC, lever_estimated(f),
                                f->cfg.converged_lever_m);
    return 1;
}

int ta_tx_change_suspect(ta_tx *f, int quiet)
{
    ta_watch_values v;
    int settled;
    if (f->chg.state != 0 || f->orient.state == TA_TX_ORIENT_SEARCHING || !values(f, &v, &settled) ||
        !settled || !ta_watch_supported(f->nis)) {
        return 0;
    }
    ta_watch_open(&f->chg, f->t_fused_us, &v, quiet);
    ta_tx_reopen_mounting(f);
    return 1;
}

/* The kept calibration as a measurement of the same mounting: the Euler angles of C_b2^b1 =
 * exp([mu x]) C_hat through their Jacobian in mu, the lever arm directly; then folded in. */
static void fuse_back(ta_tx *f, const ta_watch_values *e)
{
    const int idx[3] = {TA_TX_MU, TA_TX_MU + 1, TA_TX_MU + 2};
    ta_real j[3][3];
    ta_mat3 chat;
    int i, k;
    ta_quat_to_dcm(f->q_mis, &chat);
    if (ta_euler_jacobian(&chat, j) != 0) {
        return;
    }
    for (i = 0; i < 3; ++i) {
        ta_real now = e->angle[i];
        for (k = 0; k < 3; ++k) {
            now += j[i][k] * f->x[TA_TX_MU + k];
        }
        ta_ud_fuse(&f->cov, &f->work, f->x, idx, j[i], 3, f->chg.angle[i] - now,
                   f->chg.sigma[i] * f->chg.sigma[i]);
    }
    for (i = 0; i < 3 && lever_estimated(f); ++i) {
        const int l = TA_TX_LEV + i;
        const ta_real one = 1;
        ta_ud_fuse(&f->cov, &f->work, f->x, &l, &one, 1, f->chg.lever[i] - (f->lever[i] + f->x[l]),
                   f->chg.sigma_lever[i] * f->chg.sigma_lever[i]);
    }
    ta_tx_feedback(f);
}

void ta_tx_change_tick(ta_tx *f)
{
    ta_watch_values v;
    int d, settled;
    if (f->chg.state == 0 || !values(f, &v, &settled)) {
        return;
    }
    d = ta_watch_tick(&f->chg, f->t_fused_us, &v, lever_estimated(f), settled);
    if (d & TA_WATCH_FOUND) {
        f->count.mount_changes++;
    }
    if (d & TA_WATCH_SAME) {
        f->count.ins_jumps += f->chg.quiet ? 0u : 1u;
        fuse_back(f, &v);
    }
}

int ta_tx_get_changes(const ta_tx *f, ta_change *out, int max)
{
    if (f == NULL || out == NULL || max <= 0) {
        return 0;
    }
    return ta_watch_changes(&f->chg, out, max);
}
