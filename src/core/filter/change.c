/*
 * Telling a change of INS2's mounting from a jump of an INS's own solution.
 *
 * A calibrated filter whose measurements were gated until a group re-opened (filter.c) has
 * seen its data jump. Either INS2's mounting moved (a rotation fixed in its body, or a moved
 * lever arm) or an INS's solution stepped (fixed in the navigation frame, as an aided INS's
 * reset); until the vehicle turns the two look alike. So the mounting and the lever arm are
 * re-opened with the INS error states (their prior variance added), the calibrated values and
 * sigmas kept aside, and the filter estimates them anew from the data after the jump. The two
 * estimates then rest on disjoint data, so their difference over the sum of their variances is
 * chi-square (math/change.h):
 *  - beyond TA_WATCH_CHI2 (p = 1e-5) once settled, or TA_WATCH_CHI2_EARLY before, for the
 *    mounting or the lever arm: INS2's mounting changed, counted and kept (ta_get_changes),
 *    flagged until the new value re-converges;
 *  - re-converged within it: a jump of a solution, counted; the kept calibration is fused back
 *    in as a measurement of the mounting and lever arm, so nothing learnt before is lost.
 * A resumed calibration (ta_retest_mounting) and a gap too long to propagate are tested the
 * same way, quietly (no jump counted when the mounting held): a unit refitted while the
 * daemon was off is found, not trusted at its old angles. An INS clock restart is not: its
 * solution goes on, and re-opening there only made the estimate follow the restart's noise.
 * Meanwhile nothing reads converged (TA_FLAG_CHANGE_PENDING, with INCONSISTENT).
 */
#include <string.h>

#include "filter/filter_internal.h"
#include "filter/model.h"
#include "math/change.h"
#include "math/earth.h"
#include "math/numeric.h"
#include "math/ud.h"

static ta_real sq(ta_real v)
{
    return v * v;
}

static int lever_estimated(const ta_filter *f)
{
    return f->cfg.lever_sigma_m > 0;
}

/* The estimate now, and whether it is usable (finite) and settled (every axis, and the lever
 * arm if estimated, below its converged sigma). */
static int values(const ta_filter *f, ta_watch_values *v, int *settled)
{
    int i;
    ta_estimate_values(f, v->angle, v->sigma, v->lever, v->sigma_lever);
    for (i = 0; i < 3; ++i) {
        if (!ta_finite(v->angle[i]) || !ta_finite(v->sigma[i]) || !ta_finite(v->lever[i]) ||
            !ta_finite(v->sigma_lever[i])) {
            return 0;
        }
    }
    *settled = ta_watch_settled(v, f->cfg.converged_sigma_arcsec * TA_ARCSEC, lever_estimated(f),
                                f->cfg.converged_lever_m);
    return 1;
}

void ta_change_suspect(ta_filter *f, int quiet)
{
    ta_watch_values v;
    int i, settled;
    if (f->chg.state != 0 || !f->initialised) {
        return;       /* already open: the data since the first jump decide */
    }
    if (!values(f, &v, &settled) || !settled || !ta_watch_supported(f->nis)) {
        return;       /* nothing calibrated to keep: still converging, or its sigmas unsupported */
    }
    ta_watch_open(&f->chg, f->t_last_us, &v, quiet);
    /* every INS error state with the mounting: were only the gated group's opened, the
     * other's jump (an INS's platform angles, whose attitude updates still pass) would be
     * taken up by the open mounting as a turn of it */
    for (i = 0; i < TA_N_VEL; ++i) {
        ta_ud_add_variance(&f->cov, TA_X_VEL + i, sq(f->cfg.init_vel_sigma_mps));
    }
    for (i = 0; i < TA_N_PHI; ++i) {
        ta_ud_add_variance(&f->cov, TA_X_PHI + i, sq(f->cfg.init_att_sigma_arcsec * TA_ARCSEC));
    }
    for (i = 0; i < TA_N_POS; ++i) {  /* the 10 m the prior gives (noise.c) */
        ta_ud_add_variance(&f->cov, TA_X_POS + i, sq(TA_R(10.0) / TA_WGS84_A));
    }
    for (i = 0; i < TA_N_MU; ++i) {
        ta_ud_add_variance(&f->cov, TA_X_MU + i, sq(f->cfg.init_mis_sigma_deg * (TA_PI / 180)));
    }
    for (i = 0; i < TA_N_LEV && lever_estimated(f); ++i) {
        ta_ud_add_variance(&f->cov, TA_X_LEV + i, sq(f->cfg.lever_sigma_m));
    }
}

/* No change after all: the calibration kept aside is a measurement of the same mounting (the
 * Euler angles through their Jacobian in mu, the lever arm directly), its variance its own. */
static void fuse_back(ta_filter *f, const ta_watch_values *e)
{
    const int idx[3] = {TA_X_MU_THETA, TA_X_MU_GAMMA, TA_X_MU_PSI};
    ta_real j[3][3], mu0[3];
    ta_mat3 chat;
    int i, k;
    ta_estimate_dcm(f, &chat);
    if (ta_euler_jacobian(&chat, j) != 0) {
        return;       /* at a singular attitude the angles say nothing to fuse */
    }
    memcpy(mu0, &f->x[TA_X_MU], sizeof mu0);
    for (i = 0; i < 3; ++i) {
        ta_real now = e->angle[i];        /* the angle after the updates already made */
        for (k = 0; k < 3; ++k) {
            now += j[i][k] * (f->x[TA_X_MU + k] - mu0[k]);
        }
        ta_ud_fuse(&f->cov, &f->work, f->x, idx, j[i], 3, f->chg.angle[i] - now,
                   sq(f->chg.sigma[i]));
    }
    for (i = 0; i < TA_N_LEV && lever_estimated(f); ++i) {
        const int l = TA_X_LEV + i;
        const ta_real one = 1;
        ta_ud_fuse(&f->cov, &f->work, f->x, &l, &one, 1, f->chg.lever[i] - f->x[l],
                   sq(f->chg.sigma_lever[i]));
    }
}

void ta_change_tick(ta_filter *f)
{
    ta_watch_values v;
    int d, settled;
    if (f->chg.state == 0 || !values(f, &v, &settled)) {
        return;
    }
    d = ta_watch_tick(&f->chg, f->t_last_us, &v, lever_estimated(f), settled);
    if (d & TA_WATCH_FOUND) {
        f->count.mount_changes++;
    }
    if (d & TA_WATCH_SAME) {
        f->count.ins_jumps += f->chg.quiet ? 0u : 1u;
        fuse_back(f, &v);
    }
}

int ta_get_changes(const ta_filter *f, ta_change *out, int max)
{
    if (f == NULL || out == NULL || max <= 0) {
        return 0;
    }
    return ta_watch_changes(&f->chg, out, max);
}
