/*
 * The measurements, one pair of functions each: the per-epoch residual (summed between fusions)
 * and its fusion (H and the sequential scalar updates). docs/filter.md, "Measurements", derives
 * them; the table at its top maps each equation to its function and test.
 */
#include <string.h>

#include "math/earth.h"
#include "math/nis.h"
#include "filter/filter_internal.h"
#include "filter/model.h"

/* ---- INS1's motion: the rates the time offset and the lever arm act through -------------- */

void ta_ins1_motion(ta_filter *f, const ta_epoch *e, const ta_mat3 *c1, ta_motion *m)
{
    const ta_real (*p)[3] = (const ta_real (*)[3])f->c1_prev;
    const ta_real h = ta_us_real(e->t_us - f->t_last_us) * TA_R(1e-6);
    ta_real inv, c, cl, w[3], acc[3];
    int i;
    memset(m, 0, sizeof *m);
    if (!f->prev_ok || !(h > 0)) {
        f->mid_ok = 0;     /* the first epoch of a time line: no rate yet (one epoch of it) */
        return;
    }
    inv = 1 / h;
    /* C1 C1_prev^T = exp([w h x]) with w = w_nb^n (dC/dt = [w_nb^n x] C): w from its skew
     * part, exact to third order in the step's rotation (1e-6 relative at 0.5 rad/s) */
#define D(i, k) (c1->m[i][0] * p[k][0] + c1->m[i][1] * p[k][1] + c1->m[i][2] * p[k][2])
    w[0] = (D(2, 1) - D(1, 2)) * TA_R(0.5) * inv;
    w[1] = (D(0, 2) - D(2, 0)) * TA_R(0.5) * inv;
    w[2] = (D(1, 0) - D(0, 1)) * TA_R(0.5) * inv;
#undef D
    for (i = 0; i < 3; ++i) {
        acc[i] = (e->ins1.vel[i] - f->v1_prev[i]) * inv;
        m->w[i] = m->wl[i] = w[i];
        m->a[i] = acc[i];
    }
    if (f->mid_ok) {
        /* these are the rates of the step's middle, t - h/2; the measurement wants them
         * averaged over [t - dt, t], at t - dt/2 (at 15 ms, in a turn's onset, the difference is
         * an arcsecond): extrapolated along the change since the previous step */
        c = (h / 2 - f->x[TA_X_DT] / 2) * inv;
        c = c > 8 ? 8 : (c < -8 ? -8 : c);
        cl = (h / 2 - f->x[TA_X_DT]) * inv;   /* the lever arm's velocity: at t - dt itself */
        cl = cl > 8 ? 8 : (cl < -8 ? -8 : cl);
        for (i = 0; i < 3; ++i) {
            m->w[i] += c * (w[i] - f->w_mid[i]);
            m->a[i] += c * (acc[i] - f->a_mid[i]);
            m->wl[i] += cl * (w[i] - f->w_mid[i]);
        }
    }
    memcpy(f->w_mid, w, sizeof f->w_mid);
    memcpy(f->a_mid, acc, sizeof f->a_mid);
    f->mid_ok = 1;
}

void ta_lever_n(const ta_filter *f, const ta_mat3 *c1, ta_real r_n[3])
{
    int i;
    for (i = 0; i < 3; ++i) {
        r_n[i] = c1->m[i][0] * f->x[TA_X_LEV_X] + c1->m[i][1] * f->x[TA_X_LEV_Y] +
                 c1->m[i][2] * f->x[TA_X_LEV_Z];
    }
}

/* ---- velocity difference -----------------------------------------------------------------
 * z = v2 - v1 (E, N) = dV + (w x C_b1^n r) - a dt + noise: INS2's point moves with the rigid
 * body (w_eb ~ w_nb: the transport rate adds 1e-5 m/s at 2 m), and its record is of dt earlier
 * (a = INS1's velocity rate), and so are its errors: dV(t - dt) = dV - dt F_v x (fused in
 * ta_velocity_fuse). H = [I_2 - dt F_v | -a | [w x] C_b1^n(t - dt)] on (the states, dt, r). */

void ta_velocity_residual(ta_filter *f, const ta_epoch *e, const ta_mat3 *c1, const ta_motion *m,
                          const ta_real wq[5])
{
    const ta_real dt = f->x[TA_X_DT];
    const ta_real *w = m->wl;
    ta_real r_n[3], u[3][3], lev[3], res[TA_N_VEL];
    int i, k;
    /* the lever arm at t - dt: C_b1^n(t - dt) r = (I - dt [w x]) C_b1^n r; its velocity w x
     * that (at 15 ms and 1.2 m in a turn the centripetal part alone is 1e-4 m/s) */
    for (k = 0; k < 3; ++k) {      /* u[.][k]: column k of (I - dt [w x]) C_b1^n */
        u[0][k] = c1->m[0][k] - dt * (w[1] * c1->m[2][k] - w[2] * c1->m[1][k]);
        u[1][k] = c1->m[1][k] - dt * (w[2] * c1->m[0][k] - w[0] * c1->m[2][k]);
        u[2][k] = c1->m[2][k] - dt * (w[0] * c1->m[1][k] - w[1] * c1->m[0][k]);
    }
    for (i = 0; i < 3; ++i) {
        r_n[i] = u[i][0] * f->x[TA_X_LEV_X] + u[i][1] * f->x[TA_X_LEV_Y] + u[i][2] * f->x[TA_X_LEV_Z];
    }
    lev[0] = w[1] * r_n[2] - w[2] * r_n[1];
    lev[1] = w[2] * r_n[0] - w[0] * r_n[2];
    lev[2] = w[0] * r_n[1] - w[1] * r_n[0];
    /* the vertical difference is no state (dV_U held at 0) but a known input of the horizontal
     * errors' dynamics (filter.c, vertical_forcing) */
    f->acc_dvu += (e->ins2.vel[2] - e->ins1.vel[2]) - lev[2] + m->a[2] * dt;
    for (i = 0; i < TA_N_VEL; ++i) {
        const int a1 = i == 0 ? 1 : 2, a2 = i == 0 ? 2 : 0;  /* (w x u)_i = w_a1 u_a2 - w_a2 u_a1 */
        res[i] = (e->ins2.vel[i] - e->ins1.vel[i]) - f->x[TA_X_VEL + i] - lev[i] + m->a[i] * dt;
        f->acc_r[i] += wq[i] * res[i];
        f->acc_hv[i][0] -= wq[i] * m->a[i];
        for (k = 0; k < 3; ++k) {
            f->acc_hv[i][1 + k] += wq[i] * (w[a1] * u[a2][k] - w[a2] * u[a1][k]);
        }
        f->acc_w[i] += wq[i];
    }
    /* its white noise, from this batch's differences (rounded outputs have the quantisation
     * weights instead: their rounding would read as noise). A filter fusing every epoch has no
     * batch: its differences run across the fusions, the state's corrections in them (a few
     * seconds of pessimistic noise at the start, no more) */
    if (ta_noise_learnt(f, 0)) {
        if (f->n_vel == 0 && f->cfg.fuse_every > 1) {
            ta_nis_chain_break(&f->nis[0]);
        }
        ta_nis_diff1(&f->nis[0], res, TA_N_VEL);
    }
}

#define VEL_ROW_MAX (1 + 8 + 1 + TA_N_LEV)

int ta_velocity_fuse(ta_filter *f, ta_real dx[TA_NX])
{
    const ta_real dt = f->x[TA_X_DT];
    const int dt_on = f->cfg.time_offset_sigma_ms > 0, lev_on = f->cfg.lever_sigma_m > 0;
    int i, j, k, gated = 0;
    for (i = 0; i < TA_N_VEL && f->n_vel > 0; ++i) {
        const ta_real *frow = f->work.rows[TA_X_VEL + i];
        const ta_real n = f->acc_w[i];  /* the epochs' weights: their number unless quantised */
        int idx[VEL_ROW_MAX], m = 0;   /* 1 + F's velocity row (<= 8 more) + dt + r */
        ta_real val[VEL_ROW_MAX], pred = 0;
        /* INS2's record is of dt earlier, and so are its errors: dV(t - dt) = dV - dt dV',
         * dV' = F_v x (the velocity rows of the last propagation). At 15 ms and 50 ug it is
         * 1e-5 m/s, which in a turn moves dpsi by 0.1 arcsec. */
        idx[m] = TA_X_VEL + i;
        val[m++] = 1 - dt * frow[TA_X_VEL + i];
        for (j = 0; j < TA_X_DT; ++j) {
            if (frow[j] != 0) {
                pred += frow[j] * f->x[j];   /* f->x: the state the residuals were taken at */
                if (j != TA_X_VEL + i && m < VEL_ROW_MAX - 1 - TA_N_LEV) {
                    idx[m] = j;
                    val[m++] = -dt * frow[j];
                }
            }
        }
        if (dt_on) {
            idx[m] = TA_X_DT;
            val[m++] = f->acc_hv[i][0] / n;
        }
        for (k = 0; k < TA_N_LEV && lev_on; ++k) {
            idx[m] = TA_X_LEV + k;
            val[m++] = f->acc_hv[i][1 + k] / n;
        }
        gated |= ta_scalar_update(f, 0, idx, val, m, f->acc_r[i] / n + dt * pred,
                                  ta_noise_in_use(f, 0) / n, dx);
    }
    return gated;
}

/* ---- attitude difference -----------------------------------------------------------------
 * r = J (C_b1^n mu - phi - w dt) + noise, about INS2's attitude brought to INS1's point and
 * time: C_b2^n' = exp([rho x]) C_b2^n with rho = w dt_hat (its record is of dt earlier:
 * C(t - dt) = exp(-[w dt x]) C(t)) + theta (INS2's local level is turned by theta =
 * (-r_N / R, r_E / R, r_E tan(lat) / R) from INS1's, r_n = C_b1^n r).
 * H = J [-I | C_b1^n | -w] on (phi, mu, dt). */

/* exp([rho x]) c to second order in rho (|rho| < 0.02 rad: error below 0.3 arcsec x |rho|/0.02):
 * I + K + K^2 / 2 with K = [rho x], K^2 = rho rho^T - |rho|^2 I */
void ta_rotate_small(const ta_real rho[3], const ta_mat3 *c, ta_mat3 *out)
{
    const ta_real h = TA_R(0.5) * (rho[0] * rho[0] + rho[1] * rho[1] + rho[2] * rho[2]);
    int j;
    for (j = 0; j < 3; ++j) {
        const ta_real c0 = c->m[0][j], c1 = c->m[1][j], c2 = c->m[2][j];
        const ta_real dot = TA_R(0.5) * (rho[0] * c0 + rho[1] * c1 + rho[2] * c2);
        out->m[0][j] = (1 - h) * c0 - rho[2] * c1 + rho[1] * c2 + rho[0] * dot;
        out->m[1][j] = rho[2] * c0 + (1 - h) * c1 - rho[0] * c2 + rho[1] * dot;
        out->m[2][j] = -rho[1] * c0 + rho[0] * c1 + (1 - h) * c2 + rho[2] * dot;
    }
}

void ta_attitude_residual_sum(ta_filter *f, const ta_epoch *e, const ta_mat3 *c1,
                              const ta_mat3 *c2, const ta_motion *m, const ta_real wq[5])
{
    ta_real r[3], rho[3], r_n[3];
    ta_mat3 chat, ephi, c2c;
    int i;
    memcpy(chat.m, f->c_est, sizeof chat.m);
    memcpy(ephi.m, f->e_phi, sizeof ephi.m);
    ta_lever_n(f, c1, r_n);
    for (i = 0; i < 3; ++i) {
        rho[i] = m->w[i] * f->x[TA_X_DT];
    }
    if (r_n[0] != 0 || r_n[1] != 0) {
        const ta_real inv_r = 1 / (TA_WGS84_A + e->ins1.alt); /* R_M, R_N: 1 % of 1e-7 rad */
        rho[0] -= r_n[1] * inv_r;
        rho[1] += r_n[0] * inv_r;
        rho[2] += r_n[0] * inv_r * ta_sin(e->ins1.lat) / ta_cos(e->ins1.lat);
    }
    ta_rotate_small(rho, c2, &c2c);
    /* rounded inputs: rows of Euler increments, whose rounding errors are independent */
    if (ta_attitude_residual(f->cfg.model, ta_quantised(&f->cfg), c1, &c2c, &ephi, &chat, r,
                             f->jac) != 0) {
        f->count.att_skipped++;
        return;
    }
    if (ta_noise_learnt(f, 1)) {
        if (f->n_att == 0 && f->cfg.fuse_every > 1) {
            ta_nis_chain_break(&f->nis[1]);
        }
        ta_nis_diff1(&f->nis[1], r, 3);
    }
    for (i = 0; i < 3; ++i) {
        f->acc_r[TA_N_VEL + i] += wq[TA_N_VEL + i] * r[i];
        f->acc_ha[i] -= wq[TA_N_VEL + i] *
                        (f->jac[i][0] * m->w[0] + f->jac[i][1] * m->w[1] + f->jac[i][2] * m->w[2]);
        f->acc_w[TA_N_VEL + i] += wq[TA_N_VEL + i];
    }
    f->n_att++;
}

int ta_attitude_fuse(ta_filter *f, const ta_mat3 *c1, ta_real dx[TA_NX])
{
    const ta_real (*jac)[3] = (const ta_real (*)[3])f->jac;
    const int dt_on = f->cfg.time_offset_sigma_ms > 0;
    int i, k, gated = 0;
    for (i = 0; i < 3 && f->n_att > 0; ++i) {
        const ta_real n = f->acc_w[TA_N_VEL + i];
        int idx[TA_N_PHI + TA_N_MU + 1];
        ta_real val[TA_N_PHI + TA_N_MU + 1];
        for (k = 0; k < 3; ++k) {
            idx[k] = TA_X_PHI + k;
            val[k] = -jac[i][k];
            idx[3 + k] = TA_X_MU + k;
            val[3 + k] = jac[i][0] * c1->m[0][k] + jac[i][1] * c1->m[1][k] + jac[i][2] * c1->m[2][k];
        }
        idx[6] = TA_X_DT;
        val[6] = f->acc_ha[i] / n;
        gated |= ta_scalar_update(f, 1, idx, val, TA_N_PHI + TA_N_MU + (dt_on ? 1 : 0),
                                  f->acc_r[TA_N_VEL + i] / n,
                                  ta_noise_in_use(f, 1) / n, dx);
    }
    return gated;
}
