/*
 * The calibration filter's step: input checks, residual sums, propagation and fusion of the
 * UD-factorised error state. docs/filter.md explains the choices; model.c holds the matrices,
 * ud.c the factor algorithms, config.c the configuration, estimate.c what is read back.
 */
#include <string.h>

#include "math/earth.h"
#include "math/nis.h"
#include "filter/model.h"
#include "filter/filter_internal.h"
#include "settings/settings.h"
#include "math/rotation.h"
#include "twinalign/twinalign.h"
#include "math/ud.h"

static ta_real sq(ta_real v)
{
    return v * v;
}

/* The states that are whole values rather than errors start at their configured prior. */
static void set_prior_state(ta_filter *f)
{
    int i;
    f->x[TA_X_DT] = f->cfg.time_offset_ms * TA_R(1e-3);
    for (i = 0; i < TA_N_LEV; ++i) {
        f->x[TA_X_LEV + i] = f->cfg.lever_m[i];
    }
}

ta_status ta_init(ta_filter *f, const ta_config *cfg)
{
    if (f == NULL || cfg == NULL || !ta_config_valid(cfg)) {
        return TA_ERR_ARG;
    }
    memset(f, 0, sizeof *f);
    f->cfg = *cfg;
    ta_set_noise(f);
    set_prior_state(f);
    f->q_hat[0] = 1;
    ta_nis_reset(&f->nis[0]);
    ta_nis_reset(&f->nis[1]);
    return TA_OK;
}

static int sample_valid(const ta_ins_sample *s, ta_real vmax, ta_status *why)
{
    const ta_real v[] = {s->lat, s->lon, s->alt, s->vel[0], s->vel[1], s->vel[2],
                         s->roll, s->pitch, s->heading};
    int i;
    for (i = 0; i < (int)(sizeof v / sizeof v[0]); ++i) {
        if (!ta_finite(v[i])) {
            *why = TA_ERR_NOT_FINITE;
            return 0;
        }
    }
    if (ta_fabs(s->lat) > TA_PI / 2 || ta_fabs(s->pitch) > TA_PI / 2 ||
        ta_fabs(s->roll) > TA_PI || ta_fabs(s->heading) > 2 * TA_PI ||
        s->alt < TA_R(-1e4) || s->alt > TA_R(1e5) || ta_fabs(s->vel[0]) > vmax ||
        ta_fabs(s->vel[1]) > vmax || ta_fabs(s->vel[2]) > vmax) {
        *why = TA_ERR_RANGE;
        return 0;
    }
    return 1;
}

void ta_attitude_dcm(const ta_ins_sample *s, ta_mat3 *c)
{
    ta_euler_to_dcm(-s->heading, s->pitch, s->roll, c);
}

/* Epochs between additions of the static states' (tiny) process noise, and between the checks
 * of every variance's bounds: adding it as a batch costs the same as adding it once, and a
 * drift random walk does not care (0.32 s against 0.08 s: the same estimate to 0.001 arcsec on
 * the paper drive, 370 instructions per step less at 8 epochs per fusion). */
#define NOISE_BATCH 64u

/* x <- Phi x;  P <- Phi P Phi^T + Q dt with Phi = I + dt F (I + dt/2 F). */
static void propagate(ta_filter *f, const ta_sparse *F, ta_real dt)
{
    ta_real *dx = f->work.dx, *half = f->work.half, qdt[TA_NY];
    int k, i;
    memset(dx, 0, sizeof f->work.dx);
    for (k = 0; k < F->n; ++k) {
        dx[F->row[k]] += F->val[k] * f->x[F->col[k]];
    }
    for (i = 0; i < TA_NX; ++i) {
        half[i] = f->x[i] + dt / 2 * dx[i];
        dx[i] = 0;
    }
    for (k = 0; k < F->n; ++k) {
        dx[F->row[k]] += F->val[k] * half[F->col[k]];
    }
    for (i = 0; i < TA_NX; ++i) {
        f->x[i] += dt * dx[i];
        if (i < TA_NY) {
            qdt[i] = f->q_diag[i] * dt;
        } else {
            f->q_pending[i] += f->q_diag[i] * dt;
        }
    }
    ta_ud_time_update(&f->cov, &f->work, F, dt, qdt);
}

/* Add the pending static-state noise to the factors. */
static void add_pending_noise(ta_filter *f)
{
    ta_ud_add_pending(&f->cov, f->q_pending);
    f->since_noise = 0;
}

/*
 * One scalar measurement z = h x + v, var(v) = r, with h given by its nonzeros (idx, val).
 * innov is the residual against the prior, corrected here for the part of this epoch's update
 * already applied (dx). Returns 0, or 1 if the innovation gate rejected it.
 */
int ta_scalar_update(ta_filter *f, int group, const int *idx, const ta_real *val, int m,
                     ta_real innov, ta_real r, ta_real dx[TA_NX])
{
    ta_ud_meas *z = &f->work.z;
    ta_real *kg = f->work.kg;
    int i, k;
    TA_ASSERT(m > 0 && m <= TA_NX);
    for (k = 0; k < m; ++k) {
        innov -= val[k] * dx[idx[k]];
    }
    ta_ud_prepare(&f->cov, idx, val, m, r, z);
    f->count.updates++;
    if (f->cfg.gate_sigma > 0 && innov * innov > sq(f->cfg.gate_sigma) * z->s) {
        f->count.gated++;
        ta_nis_add(&f->nis[group], innov, z->s, 1);
        return 1;
    }
    ta_nis_add(&f->nis[group], innov, z->s, 0);
    ta_ud_update(&f->cov, z, kg);
    for (i = 0; i < TA_NX; ++i) {
        dx[i] += kg[i] * innov;
    }
    return 0;
}

void ta_estimate_dcm(const ta_filter *f, ta_mat3 *c)
{
    ta_mat3 e, q;
    ta_quat_to_dcm(f->q_hat, &q);
    ta_rotvec_to_dcm(&f->x[TA_X_MU_THETA], &e);
    ta_mat3_mul(&e, &q, c);
}

/* Refresh what every epoch's residual needs and only a fusion changes. */
void ta_refresh_derived(ta_filter *f)
{
    ta_mat3 c, e;
    const ta_real mphi[3] = {-f->x[TA_X_PHI_E], -f->x[TA_X_PHI_N], -f->x[TA_X_PHI_U]};
    ta_estimate_dcm(f, &c);
    ta_rotvec_to_dcm(mphi, &e);
    memcpy(f->c_est, c.m, sizeof c.m);
    memcpy(f->e_phi, e.m, sizeof e.m);
}

/* mu is folded into C_hat once it exceeds this [rad]: in float, adding each epoch's 1e-9 rad
 * correction to a quaternion of a 3 deg rotation would round it away; mu itself keeps it. */
#define FOLD_RAD TA_R(1e-5)

/* A measurement group's INS error states (velocity: dV; attitude: phi) get their initial
 * variance added (correlations kept, so it is exact in UD form); a calibrated filter opens its
 * mounting too, until the data tell a moved mounting from a jumped solution (change.c). */
static void reopen_group(ta_filter *f, int group)
{
    int i;
    ta_change_suspect(f, 0);
    for (i = 0; i < (group == 0 ? 2 : 3); ++i) {
        const int s = group == 0 ? TA_X_VE + i : TA_X_PHI_E + i;
        ta_ud_add_variance(&f->cov, s, group == 0 ? sq(f->cfg.init_vel_sigma_mps)
                                                  : sq(f->cfg.init_att_sigma_arcsec * TA_ARCSEC));
    }
    f->gated_run[group] = 0;
    f->count.resets++;
}

/* A measurement group gated for reset_after_s without a break: its INS error states jumped,
 * and are re-opened. */
static void track_gating(ta_filter *f, int group, int gated)
{
    const uint32_t limit = (uint32_t)(f->cfg.reset_after_s * f->cfg.rate_hz / (ta_real)f->cfg.fuse_every) + 1;
    if (!gated) {
        f->gated_run[group] = 0;
        return;
    }
    if (++f->gated_run[group] >= limit) {
        reopen_group(f, group);
    }
}

/* At each fusion, each group's consistency window (nis.c). A window that closes with most of
 * its updates gated is a lock-out the consecutive-run test above cannot see (a few updates
 * pass between the gated ones, the run starts again): its INS error states are re-opened as
 * for a jump, so that the estimate follows the data again; if the data still disagree, the
 * next window says so (TA_FLAG_INCONSISTENT). */
static void monitor(ta_filter *f)
{
    const int64_t window_us = ta_span_us(f->cfg.consistency_window_s * TA_R(1e6));
    int g;
    for (g = 0; g < 2; ++g) {
        if (ta_nis_tick(&f->nis[g], f->t_last_us, window_us)) {
            if (f->nis[g].verdict & TA_NIS_OUT) {
                f->count.inconsistent++;
            }
            if (f->nis[g].gated_frac > TA_R(0.5)) {
                reopen_group(f, g);
            }
        }
    }
}

static void clear_sums(ta_filter *f)
{
    memset(f->acc_r, 0, sizeof f->acc_r);
    memset(f->acc_hv, 0, sizeof f->acc_hv);
    memset(f->acc_ha, 0, sizeof f->acc_ha);
    memset(f->acc_f, 0, sizeof f->acc_f);
    memset(f->acc_v, 0, sizeof f->acc_v);
    memset(f->acc_c1, 0, sizeof f->acc_c1);
    memset(f->acc_w, 0, sizeof f->acc_w);
    f->acc_lat = f->acc_alt = 0;
    f->acc_dvu = 0;
    f->acc_dt_us = 0;
    f->n_vel = f->n_att = f->n_f = 0;
}

/* The INSs may have moved on arbitrarily (a new time line, a long gap): the epochs summed
 * since the last fusion are dropped and the velocity and platform-angle states get their
 * initial variance added (correlations kept: exact in UD form). Static states are kept. */
static void reopen_ins_errors(ta_filter *f)
{
    int i;
    clear_sums(f);
    for (i = 0; i < TA_N_VEL; ++i) {
        ta_ud_add_variance(&f->cov, TA_X_VEL + i, sq(f->cfg.init_vel_sigma_mps));
    }
    for (i = 0; i < TA_N_PHI; ++i) {
        ta_ud_add_variance(&f->cov, TA_X_PHI + i, sq(f->cfg.init_att_sigma_arcsec * TA_ARCSEC));
    }
    f->gated_run[0] = f->gated_run[1] = 0;
    f->prev_ok = 0;
    ta_nis_chain_break(&f->nis[0]);   /* no difference across the jump */
    ta_nis_chain_break(&f->nis[1]);
    f->count.resets++;
}

ta_status ta_retest_mounting(ta_filter *f)
{
    if (f == NULL) {
        return TA_ERR_ARG;
    }
    if (f->initialised) {
        ta_change_suspect(f, 1);
    }
    return TA_OK;
}

ta_status ta_rebase(ta_filter *f)
{
    if (f == NULL) {
        return TA_ERR_ARG;
    }
    if (!f->initialised) {
        return TA_OK;
    }
    reopen_ins_errors(f);
    f->rebase = 1;
    return TA_OK;
}

/* This epoch's residuals against the estimate held since the last fusion, into the sums, with
 * the INS1 quantities the propagation to their mean time needs. */
static void accumulate(ta_filter *f, const ta_epoch *e, const ta_mat3 *c1, const ta_mat3 *c2)
{
    ta_motion m;
    ta_real w[5] = {1, 1, 1, 1, 1};
    int i, k;
    if (ta_quantised(&f->cfg)) {
        ta_quantisation_weights(f, e, w);   /* before ta_ins1_motion: prev_ok of this step */
    }
    ta_ins1_motion(f, e, c1, &m);
    ta_velocity_residual(f, e, c1, &m, w);
    ta_attitude_residual_sum(f, e, c1, c2, &m, w);
    f->acc_dt_us += e->t_us - f->t_fused_us;
    for (i = 0; i < 3; ++i) {
        f->acc_v[i] += e->ins1.vel[i];
        for (k = 0; k < 3; ++k) {
            f->acc_c1[i][k] += c1->m[i][k];
        }
    }
    f->acc_lat += e->ins1.lat;
    f->acc_alt += e->ins1.alt;
    f->n_vel++;
    if (e->has_specific_force) {
        for (i = 0; i < 3; ++i) {
            f->acc_f[i] += c1->m[i][0] * e->f_b1[0] + c1->m[i][1] * e->f_b1[1] + c1->m[i][2] * e->f_b1[2];
        }
        f->n_f++;
    }
}

/* Whether the residuals depend on INS1's rates: through the time offset (a dt old record) or the
 * lever arm (its velocity w x r), estimated or not. The first epoch of a time line has no rate
 * (ta_ins1_motion: all zero), and it is fused alone (at the start, after a gap): taking its
 * rate as zero there made the filter confident of a wrong offset whenever the vehicle turned
 * at that moment (a drive starting in a 3 deg/s turn: 0.73 +- 0.07 ms at 20 s against 8 ms; at
 * 60 s dpsi 64 arcsec off, "converged"), so such an epoch is not fused then. */
static int needs_rates(const ta_filter *f)
{
    return f->cfg.time_offset_sigma_ms > 0 || f->cfg.lever_sigma_m > 0 || f->x[TA_X_DT] != 0 ||
           f->x[TA_X_LEV_X] != 0 || f->x[TA_X_LEV_Y] != 0 || f->x[TA_X_LEV_Z] != 0;
}

/*
 * Fuse the averaged residuals (variance r / n). They were taken against the state held since
 * the last fusion, x0; the state has since been propagated to x, so each innovation is
 * corrected by h (x - x0), as it is for the part of this fusion already applied.
 */
static void fuse(ta_filter *f, const ta_real x0[TA_NX], const ta_mat3 *c1)
{
    ta_real *dx = f->work.dx;
    int i;
    for (i = 0; i < TA_NX; ++i) {
        dx[i] = f->x[i] - x0[i];
        f->x[i] = x0[i];
    }
    TA_ASSERT(f->mid_ok || f->n_vel == 1); /* an epoch without a rate is fused alone */
    if (f->mid_ok || !needs_rates(f)) {
        track_gating(f, 0, ta_velocity_fuse(f, dx));
        if (f->n_att > 0) {
            track_gating(f, 1, ta_attitude_fuse(f, c1, dx));
        }
        monitor(f);
    }
    for (i = 0; i < TA_NX; ++i) {
        f->x[i] += dx[i];
    }
    /* fold a large misalignment correction into C_hat: C_hat <- exp([mu x]) C_hat, mu <- 0 */
    if (ta_fabs(f->x[TA_X_MU_THETA]) > FOLD_RAD || ta_fabs(f->x[TA_X_MU_GAMMA]) > FOLD_RAD ||
        ta_fabs(f->x[TA_X_MU_PSI]) > FOLD_RAD) {
        ta_quat_rotate_left(f->q_hat, &f->x[TA_X_MU_THETA]);
        f->x[TA_X_MU_THETA] = f->x[TA_X_MU_GAMMA] = f->x[TA_X_MU_PSI] = 0;
    }
    clear_sums(f);
}

/* Keep every variance within its bounds (ta_ud_bound). */
static void bound_covariance(ta_filter *f)
{
    f->count.bounded += ta_ud_bound(&f->cov, f->var_min, f->var_max);
}

static void initialise(ta_filter *f, const ta_mat3 *c1, const ta_mat3 *c2)
{
    ta_mat3 chat;
    memset(f->x, 0, sizeof f->x);
    ta_set_noise(f);
    set_prior_state(f);
    ta_mat3_tmul(c1, c2, &chat);   /* C_b2^b1 = C_b1^n^T C_b2^n, taking phi = 0 */
    ta_dcm_to_quat(&chat, f->q_hat);
    f->initialised = 1;
    ta_refresh_derived(f);
}

/* The calibration starts again at the next epoch, with the same configuration; the counters
 * go on (one more reset). */
static void restart(ta_filter *f)
{
    const ta_counters kept = f->count;
    const ta_config cfg = f->cfg;
    (void)ta_init(f, &cfg);   /* the changes found go with the calibration; their count stays */
    f->count = kept;
    f->count.resets++;
}

/* The last line of defence: a state or factor that is no longer finite (a cause not yet
 * known) restarts the calibration at the next epoch rather than poison every later one. */
static void restart_if_broken(ta_filter *f)
{
    ta_real sum = f->q_hat[0] + f->q_hat[1] + f->q_hat[2] + f->q_hat[3];
    int i;
    for (i = 0; i < TA_NX; ++i) {  /* a NaN anywhere in the factors reaches x and D at once */
        sum += f->x[i] + f->cov.d[i];
    }
    if (!ta_finite(sum)) {
        restart(f);
    }
}

/* INS2's vertical velocity difference dvu (the batch's mean, the lever arm's motion taken off)
 * drives the horizontal ones through the Coriolis and transport terms, dV' = dV x (2 w_ie + w_en)
 * + ...: -a_N dvu east, a_E dvu north. dV_U is no state (its damping loop is each INS's own), so
 * the measured difference is their known input. Left out, an INS2 whose vertical accelerometer
 * is 90 ug off (a 4 cm/s vertical difference under its damping) moved the horizontal errors by
 * 4e-6 m/s^2, which during turns reads as a heading error: a calibration started at 302 s of the
 * paper drive ended dpsi 3.2 sigma off on every seed (NEES 10), one started at 0 s not. */
static void vertical_forcing(ta_filter *f, const ta_nav *nav, ta_real dvu, ta_real dt)
{
    ta_real rm, rn;
    const ta_real cl = ta_cos(nav->lat);
    if (!(ta_fabs(dvu) < 1)) {
        return;   /* beyond any INS's vertical error: one stream's vertical velocity is not one */
    }
    ta_earth_radii(nav->lat, &rm, &rn);
    f->x[TA_X_VE] -= (2 * TA_OMEGA_IE * cl + nav->vel[0] / (rn + nav->alt)) * dvu * dt;
    f->x[TA_X_VN] += (-nav->vel[1] / (rm + nav->alt)) * dvu * dt;
}

/*
 * Propagate from the last fusion to the mean time of the epochs summed since, and fuse there:
 * averaged residuals describe the mean epoch, not the last one (taking them for the last
 * would act as a lag of half a batch, 0.1 arcsec of dpsi per 50 ug of bias at 4 epochs).
 * The caller then refreshes what the residuals need (ta_refresh_derived): called from here,
 * its trigonometry sat on this frame, the deepest stack of ta_step.
 */
static void propagate_and_fuse(ta_filter *f, int gap)
{
    ta_real *x0 = f->work.x0, vmean[3];
    const int have_f = f->n_f > 0;
    const ta_real n = (ta_real)f->n_vel;
    const int64_t t_mean = f->t_fused_us + ta_div_floor(f->acc_dt_us, f->n_vel, NULL);
    const ta_real dt = ta_us_real(t_mean - f->t_fused_us) * TA_R(1e-6);
    ta_mat3 c1;
    int i, k;
    TA_ASSERT(f->n_vel > 0); /* every epoch is in the sums before a fusion */
    for (i = 0; i < 3; ++i) {
        vmean[i] = f->acc_v[i] / n;
        for (k = 0; k < 3; ++k) {
            c1.m[i][k] = f->acc_c1[i][k] / n;
        }
    }
    memcpy(x0, f->x, sizeof f->work.x0);
    if (dt > 0) {
        ta_nav nav;
        int steps = 1;
        /* after a gap the INS errors went on evolving: sub-steps of max_gap_s; otherwise one
         * step, in sub-steps of 1 s if epochs came that far apart (a slow rate, a long
         * max_gap_s). dt is at most TA_GAP_PROPAGATE_MAX_S after a gap, 15 x max_gap_s (60 s)
         * otherwise, and a sub-step at least 1e-4 s: the quotient fits an int. */
        const ta_real len = gap ? f->cfg.max_gap_s : 1;
        TA_ASSERT(dt <= TA_R(2000));
        if (dt > len) {
            steps = (int)(dt / len) + 1;
            steps = steps > 100 ? 100 : steps;
        }
        nav.lat = f->acc_lat / n;
        nav.alt = f->acc_alt / n;
        for (i = 0; i < 3; ++i) {
            nav.vel[i] = TA_R(0.5) * (f->vel1_last[i] + vmean[i]);
        }
        /* the step runs from the last fusion's mean time to this one's: the quantities F is
         * taken at are those of its middle, dt/2 before this batch's mean (the specific force:
         * halfway between the two batches' means). This batch's mean lags them by half a
         * batch, which through C_b1^n eps and C_b1^n nab turned each turn into a dpsi error
         * growing with the batch (time offset and lever arm held: 0.09 arcsec RMS at 4 epochs,
         * 0.18 at 8, against 0.05 fusing every epoch; issue 16) */
        if (have_f) {
            for (i = 0; i < 3; ++i) {
                const ta_real m = f->acc_f[i] / (ta_real)f->n_f;
                nav.f_n[i] = f->f_last_ok ? TA_R(0.5) * (f->f_last[i] + m) : m;
            }
        } else {
            ta_specific_force(nav.lat, nav.alt, f->vel1_last, vmean, dt, nav.f_n);
        }
        {   /* C_b1^n: the batch's mean brought back by tau = dt/2 along INS1's rate, C(t - tau)
             * = exp(-[w tau x]) C(t); the rotation kept below 0.02 rad (a slow rate) */
            const ta_real *w = f->w_mid;
            const ta_real turn = ta_fabs(w[0]) + ta_fabs(w[1]) + ta_fabs(w[2]);
            ta_real tau = f->mid_ok ? dt / 2 : 0, rho[3];
            if (tau * turn > TA_R(0.02)) {
                tau = TA_R(0.02) / turn;
            }
            for (k = 0; k < 3; ++k) {
                rho[k] = -tau * w[k];
            }
            ta_rotate_small(rho, &c1, &nav.c_b1n);
        }
        ta_error_dynamics(&nav, f->work.rows, &f->work.F);
        for (i = 0; i < steps; ++i) {
            propagate(f, &f->work.F, dt / (ta_real)steps);
        }
        vertical_forcing(f, &nav, f->acc_dvu / n, dt);
    }
    for (i = 0; i < 3 && have_f; ++i) {
        f->f_last[i] = f->acc_f[i] / (ta_real)f->n_f;   /* before the fusion clears the sums */
    }
    f->f_last_ok = have_f;
    fuse(f, x0, &c1);
    if (++f->since_noise >= NOISE_BATCH / f->cfg.fuse_every || gap) {
        add_pending_noise(f);
        bound_covariance(f);
    }
    f->t_fused_us = t_mean;
    memcpy(f->vel1_last, vmean, sizeof vmean);
    restart_if_broken(f);
}

/* The pairing moved INS2's data by another shift: the offset that remains moves the other way
 * (exact: a known change of the state's mean). If that puts it beyond three prior sigmas, the
 * epochs so far were paired with an offset the filter's linear model cannot bridge (the coarse
 * search has just found it): the calibration starts again, on the new pairing. */
static void follow_shift(ta_filter *f, int64_t shift_us)
{
    const ta_real moved = ta_us_real(shift_us - f->shift_us) * TA_R(1e-6);
    const ta_real rest = f->x[TA_X_DT] - moved - f->cfg.time_offset_ms * TA_R(1e-3);
    const ta_real lim = 3 * f->cfg.time_offset_sigma_ms * TA_R(1e-3);
    f->shift_us = shift_us;
    f->x[TA_X_DT] -= moved;
    if (rest * rest > lim * lim + TA_R(1e-12)) {
        restart(f);          /* this epoch initialises it, with its shift */
    }
}

/* This epoch starts the time line: nothing to propagate from. */
static void start_time_line(ta_filter *f, const ta_epoch *e)
{
    int i;
    f->t_fused_us = e->t_us;
    f->t_last_us = e->t_us;
    for (i = 0; i < 3; ++i) {
        f->vel1_last[i] = e->ins1.vel[i];
    }
    f->f_last_ok = 0;
}


ta_status ta_step(ta_filter *f, const ta_epoch *e)
{
    ta_status why = TA_OK, result = TA_OK;
    ta_mat3 c1, c2;
    int i, first = 0;
    if (f == NULL || e == NULL) {
        return TA_ERR_ARG;
    }
    f->count.epochs++;
    if (!sample_valid(&e->ins1, f->cfg.max_speed_mps, &why) ||
        !sample_valid(&e->ins2, f->cfg.max_speed_mps, &why)) {
        f->count.rejected_input++;
        return why;
    }
    if (e->has_specific_force) {
        for (i = 0; i < 3; ++i) {
            if (!ta_finite(e->f_b1[i]) || ta_fabs(e->f_b1[i]) > TA_R(1e3)) {
                f->count.rejected_input++;
                return ta_finite(e->f_b1[i]) ? TA_ERR_RANGE : TA_ERR_NOT_FINITE;
            }
        }
    }
    if (e->t_us > TA_T_MAX_US || e->t_us < -TA_T_MAX_US || e->ins2_shift_us > TA_SHIFT_MAX_US ||
        e->ins2_shift_us < -TA_SHIFT_MAX_US) {
        f->count.rejected_input++;
        return TA_ERR_RANGE;
    }
    if (f->initialised && e->ins2_shift_us != f->shift_us) {
        follow_shift(f, e->ins2_shift_us);
    }
    if (f->initialised && f->rebase) {
        /* a new time line: this epoch starts it, as after a gap of no known length */
        f->rebase = 0;
        start_time_line(f, e);
        f->count.gaps++;
        result = TA_GAP;
    } else if (f->initialised) {
        const int64_t dt_us = e->t_us - f->t_last_us; /* both within TA_T_MAX_US: no overflow */
        if (dt_us <= 0 || ta_us_real(dt_us) * TA_R(1e-6) * f->cfg.rate_hz < TA_R(0.5)) {
            f->count.rejected_input++;
            f->count.rejected_time++;
            return dt_us <= 0 ? TA_ERR_TIME_ORDER : TA_ERR_TIME_STEP;
        }
        if (ta_us_real(dt_us) * TA_R(1e-6) > f->cfg.max_gap_s) {
            f->count.gaps++;
            result = TA_GAP;
            if (f->n_vel > 0) {
                /* the epochs before the gap are fused at their own mean time, never averaged
                 * with one after it (found by fuzz_step: a 586 s gap put the fusion 537 s
                 * before the epoch it then had to propagate to) */
                propagate_and_fuse(f, 0);
                ta_change_tick(f);   /* here: the step's frame is the shallower */
                ta_refresh_derived(f);
            }
            if (e->t_us - f->t_fused_us > (int64_t)TA_GAP_PROPAGATE_MAX_S * 1000000) {
                reopen_ins_errors(f);  /* too long to extrapolate: a new time line */
                ta_change_suspect(f, 1);   /* long enough to refit a unit: tested (change.c) */
                start_time_line(f, e);
            }
        }
    }
    ta_attitude_dcm(&e->ins1, &c1);
    ta_attitude_dcm(&e->ins2, &c2);
    if (!f->initialised) {
        initialise(f, &c1, &c2);
        f->t_fused_us = e->t_us;
        f->t_start_us = e->t_us;
        /* a pairing that applies a shift (configured, or found by its coarse search) has put
         * INS2 where it expects it: the offset that remains starts at 0 */
        f->shift_us = e->ins2_shift_us;
        if (e->ins2_shift_us != 0) {
            f->x[TA_X_DT] = 0;
        }
        first = 1;
    }
    if (result == TA_GAP) {
        f->prev_ok = 0;     /* no rate across a gap, and no difference of residuals */
        ta_nis_chain_break(&f->nis[0]);
        ta_nis_chain_break(&f->nis[1]);
    }
    accumulate(f, e, &c1, &c2);
    if (first || result == TA_GAP || f->n_vel >= f->cfg.fuse_every) {
        propagate_and_fuse(f, result == TA_GAP);
        ta_change_tick(f);
        ta_refresh_derived(f);
    }
    memcpy(f->c1_prev, c1.m, sizeof c1.m);
    memcpy(f->v1_prev, e->ins1.vel, sizeof f->v1_prev);
    f->prev_ok = 1;
    f->t_last_us = e->t_us;
    f->count.used++;
    return result;
}

