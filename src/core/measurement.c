/*
 * The measurements, one pair of functions each: the per-epoch residual (summed between fusions)
 * and its fusion (H and the sequential scalar updates). docs/filter.md, "Measurements", derives
 * them; the table at its top maps each equation to its function and test.
 */
#include <string.h>

#include "internal.h"
#include "model.h"

/* ---- velocity difference: z = v2 - v1 (E, N) = dV + noise, H = [I_2 | 0] ------------------- */

void ta_velocity_residual(ta_filter *f, const ta_epoch *e)
{
    int i;
    for (i = 0; i < TA_N_VEL; ++i) {
        f->acc_r[i] += (e->ins2.vel[i] - e->ins1.vel[i]) - f->x[TA_X_VEL + i];
    }
}

int ta_velocity_fuse(ta_filter *f, ta_real dx[TA_NX])
{
    int i, gated = 0;
    for (i = 0; i < TA_N_VEL && f->n_vel > 0; ++i) {
        const int idx = TA_X_VEL + i;
        const ta_real one = 1;
        gated |= ta_scalar_update(f, &idx, &one, 1, f->acc_r[i] / (ta_real)f->n_vel,
                                  f->r_e[0] / (ta_real)f->n_vel, dx);
    }
    return gated;
}

/* ---- attitude difference: r = J (C_b1^n mu - phi) + noise, H = J [-I | C_b1^n] on (phi, mu) -- */

void ta_attitude_residual_sum(ta_filter *f, const ta_mat3 *c1, const ta_mat3 *c2)
{
    ta_real r[3];
    ta_mat3 chat, ephi;
    int i;
    memcpy(chat.m, f->c_est, sizeof chat.m);
    memcpy(ephi.m, f->e_phi, sizeof ephi.m);
    if (ta_attitude_residual(f->cfg.model, c1, c2, &ephi, &chat, r, f->jac) != 0) {
        f->count.att_skipped++;
        return;
    }
    for (i = 0; i < 3; ++i) {
        f->acc_r[TA_N_VEL + i] += r[i];
    }
    f->n_att++;
}

int ta_attitude_fuse(ta_filter *f, const ta_mat3 *c1, ta_real dx[TA_NX])
{
    const ta_real (*jac)[3] = (const ta_real (*)[3])f->jac;
    int i, k, gated = 0;
    for (i = 0; i < 3 && f->n_att > 0; ++i) {
        int idx[TA_N_PHI + TA_N_MU];
        ta_real val[TA_N_PHI + TA_N_MU];
        for (k = 0; k < 3; ++k) {
            idx[k] = TA_X_PHI + k;
            val[k] = -jac[i][k];
            idx[3 + k] = TA_X_MU + k;
            val[3 + k] = jac[i][0] * c1->m[0][k] + jac[i][1] * c1->m[1][k] + jac[i][2] * c1->m[2][k];
        }
        gated |= ta_scalar_update(f, idx, val, TA_N_PHI + TA_N_MU,
                                  f->acc_r[TA_N_VEL + i] / (ta_real)f->n_att,
                                  f->r_e[1] / (ta_real)f->n_att, dx);
    }
    return gated;
}
