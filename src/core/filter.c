/*
 * The calibration filter: configuration, propagation, sequential Joseph-form updates.
 * docs/filter.md explains the choices; model.c holds the matrices.
 */
#include <string.h>

#include "earth.h"
#include "model.h"
#include "internal.h"
#include "rotation.h"
#include "twinalign/twinalign.h"
#include "ud.h"

#define DEG (TA_PI / 180)
#define DPH (DEG / 3600)                  /* deg/h -> rad/s */
#define DPSH (DEG / 60)                   /* deg/sqrt(h) -> rad/sqrt(s) */
#define UG (TA_R(9.80665e-6))             /* micro-g -> m/s^2 */

void ta_config_default(ta_config *cfg)
{
    int i;
    if (cfg == NULL) {
        return;
    }
    memset(cfg, 0, sizeof *cfg);
    cfg->model = TA_MODEL_DCM;
    cfg->rate_hz = 200;
    cfg->max_gap_s = TA_R(0.1);
    for (i = 0; i < 2; ++i) {
        cfg->gyro_bias_dph[i] = TA_R(0.01);
        cfg->gyro_arw_dpsh[i] = TA_R(0.001);
        cfg->accel_bias_ug[i] = 50;
        cfg->accel_vrw_ugpshz[i] = TA_R(0.2);
    }
    cfg->gyro_bias_rw_dph_sqrth = TA_R(0.001);
    cfg->accel_bias_rw_ug_sqrts = TA_R(0.01);
    cfg->vel_noise_mps = TA_R(1e-3);
    cfg->att_noise_arcsec = 1;
    cfg->init_vel_sigma_mps = TA_R(0.1);
    cfg->init_att_sigma_arcsec = 600;
    cfg->init_mis_sigma_deg = 1;
    cfg->converged_sigma_arcsec = 2;
    cfg->gate_sigma = 6;
    cfg->reset_after_s = 1;
    cfg->fuse_every = 4;
    cfg->max_speed_mps = 300;
}

int ta_finite(ta_real v)
{
    /* no isfinite(): freestanding builds may lack it; NaN fails v == v, Inf fails the bound */
    return v == v && v <= TA_R(3.0e38) && v >= TA_R(-3.0e38);
}

int ta_config_valid(const ta_config *c)
{
    int i, ok = 1;
    const ta_real *pos[] = {&c->rate_hz, &c->max_gap_s, &c->vel_noise_mps, &c->att_noise_arcsec,
                            &c->init_vel_sigma_mps, &c->init_att_sigma_arcsec,
                            &c->init_mis_sigma_deg, &c->converged_sigma_arcsec, &c->max_speed_mps,
                            &c->reset_after_s};
    const ta_real *nonneg[] = {&c->gyro_bias_dph[0], &c->gyro_bias_dph[1], &c->gyro_arw_dpsh[0],
                               &c->gyro_arw_dpsh[1], &c->accel_bias_ug[0], &c->accel_bias_ug[1],
                               &c->accel_vrw_ugpshz[0], &c->accel_vrw_ugpshz[1],
                               &c->gyro_bias_rw_dph_sqrth, &c->accel_bias_rw_ug_sqrts,
                               &c->gate_sigma};
    for (i = 0; i < (int)(sizeof pos / sizeof pos[0]); ++i) {
        ok &= ta_finite(*pos[i]) && *pos[i] > 0;
    }
    for (i = 0; i < (int)(sizeof nonneg / sizeof nonneg[0]); ++i) {
        ok &= ta_finite(*nonneg[i]) && *nonneg[i] >= 0;
    }
    ok &= c->model == TA_MODEL_DCM || c->model == TA_MODEL_PAPER;
    ok &= c->fuse_every >= 1 && c->fuse_every <= 16;
    ok &= c->rate_hz <= 10000 && c->max_gap_s * c->rate_hz >= 1 && c->init_mis_sigma_deg <= 30;
    return ok;
}

static ta_real sq(ta_real v)
{
    return v * v;
}

/* Initial covariance, process noise and variance bounds from the sensor grades. */
void ta_set_noise(ta_filter *f)
{
    const ta_config *c = &f->cfg;
    const ta_real eps0 = (sq(c->gyro_bias_dph[0]) + sq(c->gyro_bias_dph[1])) * sq(DPH);
    const ta_real nab0 = (sq(c->accel_bias_ug[0]) + sq(c->accel_bias_ug[1])) * sq(UG);
    const ta_real att0 = sq(c->init_att_sigma_arcsec * TA_ARCSEC);
    const ta_real mis0 = sq(c->init_mis_sigma_deg * DEG);
    const ta_real vel0 = sq(c->init_vel_sigma_mps);
    const ta_real pos0 = sq(TA_R(10.0) / TA_WGS84_A);   /* 10 m: the INSs start together */
    int i;
    memset(&f->cov, 0, sizeof f->cov);
    for (i = 0; i < TA_NX; ++i) {
        ta_real p0, q, lo, hi;
        if (i <= TA_X_VN) {
            p0 = vel0;
            q = (sq(c->accel_vrw_ugpshz[0]) + sq(c->accel_vrw_ugpshz[1])) * sq(UG);
            lo = TA_R(1e-14);
            hi = TA_R(1e4);
        } else if (i <= TA_X_PHI_U) {
            p0 = att0;
            q = (sq(c->gyro_arw_dpsh[0]) + sq(c->gyro_arw_dpsh[1])) * sq(DPSH);
            lo = sq(TA_R(1e-4) * TA_ARCSEC);
            hi = sq(TA_R(10.0) * DEG);
        } else if (i <= TA_X_DLAT) {
            p0 = pos0;
            q = 0;
            lo = TA_R(1e-24);
            hi = sq(TA_R(1e4) / TA_WGS84_A);
        } else if (i <= TA_X_EPS_Z) {
            p0 = eps0 > 0 ? eps0 : sq(TA_R(1e-4) * DPH);
            q = sq(c->gyro_bias_rw_dph_sqrth * DPH / 60);
            lo = sq(TA_R(1e-6) * DPH);
            hi = sq(TA_R(10.0) * DPH);
        } else if (i <= TA_X_NAB_Z) {
            p0 = nab0 > 0 ? nab0 : sq(TA_R(0.1) * UG);
            q = sq(c->accel_bias_rw_ug_sqrts * UG);
            lo = sq(TA_R(1e-3) * UG);
            hi = sq(TA_R(1e4) * UG);
        } else {
            p0 = mis0;
            q = 0;
            lo = sq(TA_R(1e-4) * TA_ARCSEC);
            hi = sq(TA_R(30.0) * DEG);
        }
        f->cov.ut[i][i] = 1;
        f->cov.d[i] = p0;
        f->q_diag[i] = q;
        f->var_min[i] = lo;
        f->var_max[i] = hi;
    }
    f->r_e[0] = sq(c->vel_noise_mps);
    f->r_e[1] = sq(c->att_noise_arcsec * TA_ARCSEC);
}

ta_status ta_init(ta_filter *f, const ta_config *cfg)
{
    if (f == NULL || cfg == NULL || !ta_config_valid(cfg)) {
        return TA_ERR_ARG;
    }
    memset(f, 0, sizeof *f);
    f->cfg = *cfg;
    ta_set_noise(f);
    f->q_hat[0] = 1;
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

static void attitude_dcm(const ta_ins_sample *s, ta_mat3 *c)
{
    ta_euler_to_dcm(-s->heading, s->pitch, s->roll, c);
}

/* Epochs between additions of the static states' (tiny) process noise; adding it as a
 * batch costs the same as adding it once, and a drift random walk does not care. */
#define NOISE_BATCH 16u

/* x <- Phi x;  P <- Phi P Phi^T + Q dt with Phi = I + dt F (I + dt/2 F). */
static void propagate(ta_filter *f, const ta_sparse *F, ta_real dt)
{
    ta_real dx[TA_NX] = {0}, half[TA_NX], qdt[TA_NY];
    int k, i;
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
    ta_ud_time_update(&f->cov, F, dt, qdt);
}

/* Add the pending static-state noise to the factors. */
static void add_pending_noise(ta_filter *f)
{
    int i;
    for (i = TA_NY; i < TA_NX; ++i) {
        if (f->q_pending[i] > 0) {
            ta_ud_add_variance(&f->cov, i, f->q_pending[i]);
            f->q_pending[i] = 0;
        }
    }
    f->since_noise = 0;
}

/*
 * One scalar measurement z = h x + v, var(v) = r, with h given by its nonzeros (idx, val).
 * innov is the residual against the prior, corrected here for the part of this epoch's update
 * already applied (dx). Returns 0, or 1 if the innovation gate rejected it.
 */
static int scalar_update(ta_filter *f, const int *idx, const ta_real *val, int m, ta_real innov,
                         ta_real r, ta_real dx[TA_NX])
{
    ta_real kg[TA_NX];
    ta_ud_meas z;
    int i, k;
    for (k = 0; k < m; ++k) {
        innov -= val[k] * dx[idx[k]];
    }
    ta_ud_prepare(&f->cov, idx, val, m, r, &z);
    if (f->cfg.gate_sigma > 0 && innov * innov > sq(f->cfg.gate_sigma) * z.s) {
        f->count.gated++;
        return 1;
    }
    ta_ud_update(&f->cov, &z, kg);
    for (i = 0; i < TA_NX; ++i) {
        dx[i] += kg[i] * innov;
    }
    return 0;
}

/* The misalignment estimate C_b2^b1 = exp([mu x]) C_hat. */
static void estimate_dcm(const ta_filter *f, ta_mat3 *c)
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
    estimate_dcm(f, &c);
    ta_rotvec_to_dcm(mphi, &e);
    memcpy(f->c_est, c.m, sizeof c.m);
    memcpy(f->e_phi, e.m, sizeof e.m);
}

/* mu is folded into C_hat once it exceeds this [rad]: in float, adding each epoch's 1e-9 rad
 * correction to a quaternion of a 3 deg rotation would round it away; mu itself keeps it. */
#define FOLD_RAD TA_R(1e-5)

/* A measurement group gated for reset_after_s without a break: its INS error states jumped.
 * They get their initial variance added (correlations kept, so it is exact in UD form). */
static void track_gating(ta_filter *f, int group, int gated)
{
    const uint32_t limit = (uint32_t)(f->cfg.reset_after_s * f->cfg.rate_hz / (ta_real)f->cfg.fuse_every) + 1;
    int i;
    if (!gated) {
        f->gated_run[group] = 0;
        return;
    }
    if (++f->gated_run[group] < limit) {
        return;
    }
    for (i = 0; i < (group == 0 ? 2 : 3); ++i) {
        const int s = group == 0 ? TA_X_VE + i : TA_X_PHI_E + i;
        ta_ud_add_variance(&f->cov, s, group == 0 ? sq(f->cfg.init_vel_sigma_mps)
                                                  : sq(f->cfg.init_att_sigma_arcsec * TA_ARCSEC));
    }
    f->gated_run[group] = 0;
    f->count.resets++;
}

/* This epoch's residuals against the estimate held since the last fusion, into the sums. */
static void accumulate(ta_filter *f, const ta_epoch *e, const ta_mat3 *c1, const ta_mat3 *c2)
{
    ta_real r[3];
    ta_mat3 chat, ephi;
    int i;
    int k;
    for (i = 0; i < 2; ++i) {
        f->acc_r[i] += (e->ins2.vel[i] - e->ins1.vel[i]) - f->x[TA_X_VE + i];
    }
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
    memcpy(chat.m, f->c_est, sizeof chat.m);
    memcpy(ephi.m, f->e_phi, sizeof ephi.m);
    if (ta_attitude_residual(f->cfg.model, c1, c2, &ephi, &chat, r, f->jac) != 0) {
        f->count.att_skipped++;
    } else {
        for (i = 0; i < 3; ++i) {
            f->acc_r[2 + i] += r[i];
        }
        f->n_att++;
    }
    if (e->has_specific_force) {
        for (i = 0; i < 3; ++i) {
            f->acc_f[i] += c1->m[i][0] * e->f_b1[0] + c1->m[i][1] * e->f_b1[1] + c1->m[i][2] * e->f_b1[2];
        }
        f->n_f++;
    }
}

/*
 * Fuse the averaged residuals (variance r / n). They were taken against the state held since
 * the last fusion, x0; the state has since been propagated to x, so each innovation is
 * corrected by h (x - x0), as it is for the part of this fusion already applied.
 */
static void fuse(ta_filter *f, const ta_real x0[TA_NX], const ta_mat3 *c1)
{
    ta_real dx[TA_NX];
    int i, k, gated = 0;
    for (i = 0; i < TA_NX; ++i) {
        dx[i] = f->x[i] - x0[i];
        f->x[i] = x0[i];
    }
    for (i = 0; i < 2 && f->n_vel > 0; ++i) {
        const int idx = TA_X_VE + i;
        const ta_real one = 1;
        gated |= scalar_update(f, &idx, &one, 1, f->acc_r[i] / (ta_real)f->n_vel,
                               f->r_e[0] / (ta_real)f->n_vel, dx);
    }
    track_gating(f, 0, gated);
    gated = 0;
    for (i = 0; i < 3 && f->n_att > 0; ++i) {
        int idx[6];
        ta_real val[6];
        const ta_real (*jac)[3] = (const ta_real (*)[3])f->jac;
        for (k = 0; k < 3; ++k) {       /* h = J [-I | C_b1^n] on (phi, mu) */
            idx[k] = TA_X_PHI_E + k;
            val[k] = -jac[i][k];
            idx[3 + k] = TA_X_MU_THETA + k;
            val[3 + k] = jac[i][0] * c1->m[0][k] + jac[i][1] * c1->m[1][k] + jac[i][2] * c1->m[2][k];
        }
        gated |= scalar_update(f, idx, val, 6, f->acc_r[2 + i] / (ta_real)f->n_att,
                               f->r_e[1] / (ta_real)f->n_att, dx);
    }
    if (f->n_att > 0) {
        track_gating(f, 1, gated);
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
    memset(f->acc_r, 0, sizeof f->acc_r);
    memset(f->acc_f, 0, sizeof f->acc_f);
    memset(f->acc_v, 0, sizeof f->acc_v);
    memset(f->acc_c1, 0, sizeof f->acc_c1);
    f->acc_lat = f->acc_alt = 0;
    f->acc_dt_us = 0;
    f->n_vel = f->n_att = f->n_f = 0;
    ta_refresh_derived(f);
}

/* Keep every variance within its bounds: a shrunk state keeps its correlations; a variance
 * below its floor (or a non-positive factor) gets the missing variance added. */
static void bound_covariance(ta_filter *f)
{
    int i;
    for (i = 0; i < TA_NX; ++i) {
        const ta_real p = ta_ud_element(&f->cov, i, i);
        if (!(f->cov.d[i] > 0) || !ta_finite(p)) {
            int j;   /* a broken factor: the state restarts uncorrelated at its floor */
            f->count.bounded++;
            for (j = 0; j < TA_NX; ++j) {
                if (j > i) {
                    f->cov.ut[j][i] = 0;
                } else if (j < i) {
                    f->cov.ut[i][j] = 0;
                }
            }
            f->cov.d[i] = f->var_min[i];
        } else if (p < f->var_min[i]) {
            f->count.bounded++;
            ta_ud_add_variance(&f->cov, i, f->var_min[i] - p);
        } else if (p > f->var_max[i]) {
            f->count.bounded++;
            ta_ud_scale_state(&f->cov, i, ta_sqrt(f->var_max[i] / p));
        }
    }
}

static void initialise(ta_filter *f, const ta_mat3 *c1, const ta_mat3 *c2)
{
    ta_mat3 chat;
    memset(f->x, 0, sizeof f->x);
    ta_set_noise(f);
    ta_mat3_tmul(c1, c2, &chat);   /* C_b2^b1 = C_b1^n^T C_b2^n, taking phi = 0 */
    ta_dcm_to_quat(&chat, f->q_hat);
    f->initialised = 1;
    ta_refresh_derived(f);
}

/*
 * Propagate from the last fusion to the mean time of the epochs summed since, and fuse there:
 * averaged residuals describe the mean epoch, not the last one (taking them for the last
 * would act as a lag of half a batch, 0.1 arcsec of dpsi per 50 ug of bias at 4 epochs).
 */
static void propagate_and_fuse(ta_filter *f, int gap)
{
    ta_real x0[TA_NX], vmean[3];
    const ta_real n = (ta_real)f->n_vel;
    const int64_t t_mean = f->t_fused_us + f->acc_dt_us / (int64_t)f->n_vel;
    const ta_real dt = (ta_real)(t_mean - f->t_fused_us) * TA_R(1e-6);
    ta_mat3 c1;
    int i, k;
    for (i = 0; i < 3; ++i) {
        vmean[i] = f->acc_v[i] / n;
        for (k = 0; k < 3; ++k) {
            c1.m[i][k] = f->acc_c1[i][k] / n;
        }
    }
    memcpy(x0, f->x, sizeof x0);
    if (dt > 0) {
        ta_nav nav;
        ta_sparse F;
        int steps = 1;
        if (gap) {   /* the INS errors went on evolving: propagate in sub-steps */
            steps = (int)(dt / f->cfg.max_gap_s) + 1;
            steps = steps > 100 ? 100 : steps;
        }
        nav.lat = f->acc_lat / n;
        nav.alt = f->acc_alt / n;
        for (i = 0; i < 3; ++i) {
            nav.vel[i] = TA_R(0.5) * (f->vel1_last[i] + vmean[i]);
        }
        if (f->n_f > 0) {
            for (i = 0; i < 3; ++i) {
                nav.f_n[i] = f->acc_f[i] / (ta_real)f->n_f;
            }
        } else {
            ta_specific_force(nav.lat, nav.alt, f->vel1_last, vmean, dt, nav.f_n);
        }
        nav.c_b1n = c1;
        ta_error_dynamics(&nav, &F);
        for (i = 0; i < steps; ++i) {
            propagate(f, &F, dt / (ta_real)steps);
        }
    }
    fuse(f, x0, &c1);
    if (++f->since_noise >= NOISE_BATCH / f->cfg.fuse_every || gap) {
        add_pending_noise(f);
        bound_covariance(f);
    }
    f->t_fused_us = t_mean;
    memcpy(f->vel1_last, vmean, sizeof vmean);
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
    if (f->initialised) {
        const int64_t dt_us = e->t_us - f->t_last_us;
        if (dt_us <= 0 || (ta_real)dt_us * TA_R(1e-6) * f->cfg.rate_hz < TA_R(0.5)) {
            f->count.rejected_input++;
            f->count.rejected_time++;
            return dt_us <= 0 ? TA_ERR_TIME_ORDER : TA_ERR_TIME_STEP;
        }
        if ((ta_real)dt_us * TA_R(1e-6) > f->cfg.max_gap_s) {
            f->count.gaps++;
            result = TA_GAP;
        }
    }
    attitude_dcm(&e->ins1, &c1);
    attitude_dcm(&e->ins2, &c2);
    if (!f->initialised) {
        initialise(f, &c1, &c2);
        f->t_fused_us = e->t_us;
        first = 1;
    }
    accumulate(f, e, &c1, &c2);
    if (first || result == TA_GAP || f->n_vel >= f->cfg.fuse_every) {
        propagate_and_fuse(f, result == TA_GAP);
    }
    f->t_last_us = e->t_us;
    f->count.used++;
    return result;
}

static int covariance_healthy(const ta_filter *f)
{
    int i, j;
    for (i = 0; i < TA_NX; ++i) {
        if (!ta_finite(f->x[i]) || !ta_finite(f->cov.d[i]) || !(f->cov.d[i] > 0)) {
            return 0;
        }
        for (j = i + 1; j < TA_NX; ++j) {
            if (!ta_finite(f->cov.ut[j][i])) {
                return 0;
            }
        }
    }
    return 1;
}

void ta_get_estimate(const ta_filter *f, ta_estimate *out)
{
    ta_mat3 chat;
    ta_real psi, theta, gamma, j[3][3];
    int i, a, b;
    if (f == NULL || out == NULL) {
        return;
    }
    memset(out, 0, sizeof *out);
    out->count = f->count;
    if (!f->initialised) {
        return;
    }
    out->t_us = f->t_last_us;
    estimate_dcm(f, &chat);
    ta_dcm_to_euler(&chat, &psi, &theta, &gamma);
    out->angle[0] = theta;
    out->angle[1] = gamma;
    out->angle[2] = psi;
    /* sigma of the Euler angles: J P_mu J^T with C_b2^b1 = exp([mu x]) C_hat */
    if (ta_euler_jacobian(&chat, j) == 0) {
        for (i = 0; i < 3; ++i) {
            ta_real v = 0;
            for (a = 0; a < 3; ++a) {
                for (b = 0; b < 3; ++b) {
                    v += j[i][a] * ta_ud_element(&f->cov, TA_X_MU_THETA + a, TA_X_MU_THETA + b) *
                         j[i][b];
                }
            }
            out->sigma[i] = ta_sqrt(v > 0 ? v : 0);
        }
    } else {
        for (i = 0; i < 3; ++i) {
            out->sigma[i] = ta_sqrt(ta_ud_element(&f->cov, TA_X_MU_THETA + i, TA_X_MU_THETA + i));
        }
    }
    out->flags = TA_FLAG_INITIALISED;
    for (i = 0; i < 3; ++i) {
        if (out->sigma[i] < f->cfg.converged_sigma_arcsec * TA_ARCSEC) {
            out->flags |= TA_FLAG_CONV_THETA << i;
        }
    }
    if (covariance_healthy(f)) {
        out->flags |= TA_FLAG_HEALTHY;
    }
}

ta_status ta_compensate(const ta_filter *f, const ta_ins_sample *ins2, ta_real *roll,
                        ta_real *pitch, ta_real *heading)
{
    ta_mat3 c2, chat, c;
    ta_real psi, theta, gamma;
    if (f == NULL || ins2 == NULL || roll == NULL || pitch == NULL || heading == NULL) {
        return TA_ERR_ARG;
    }
    attitude_dcm(ins2, &c2);
    estimate_dcm(f, &chat);
    ta_mat3_mult(&c2, &chat, &c);   /* C_b2^n C_hat^T = estimated C_b1^n */
    ta_dcm_to_euler(&c, &psi, &theta, &gamma);
    *roll = gamma;
    *pitch = theta;
    *heading = -psi;
    if (*heading < 0) {
        *heading += 2 * TA_PI;
    }
    return TA_OK;
}

const char *ta_status_str(ta_status s)
{
    switch (s) {
    case TA_OK: return "ok";
    case TA_GAP: return "gap: resumed after a long time step";
    case TA_ERR_ARG: return "invalid argument";
    case TA_ERR_NOT_FINITE: return "input not finite (NaN or Inf)";
    case TA_ERR_RANGE: return "input out of range";
    case TA_ERR_TIME_ORDER: return "time tag not after the last epoch";
    case TA_ERR_TIME_STEP: return "time step too short";
    case TA_ERR_BLOB_SIZE: return "state blob too small or truncated";
    case TA_ERR_BLOB_FORMAT: return "not a twinalign state blob of this version and type";
    case TA_ERR_BLOB_CRC: return "state blob corrupt (CRC mismatch)";
    case TA_ERR_NOT_READY: return "filter not initialised";
    }
    return "unknown status";
}
