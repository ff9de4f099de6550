/* The transfer filter's covariance (UD factors, math/ud.h, the dual-INS filter's routines: the
 * states are laid out for them, the dynamic ones, phi and dv, first): the slave's rows opened
 * at its start, the propagation over one IMU sample, the noise and the bounds. */
#include <string.h>

#include "math/numeric.h"
#include "math/ud.h"
#include "transfer/transfer_internal.h"

#define NOISE_EVERY 16                /* static-state noise added every this many samples */

ta_real ta_tx_var(const ta_tx *f, int i)
{
    return ta_ud_element(&f->cov, i, i);
}

/* State i made independent of every other with variance v: its row and column of U cleared. */
static void decouple(ta_tx *f, int i, ta_real v)
{
    int j;
    for (j = 0; j < TA_NX; ++j) {
        if (j > i) {
            f->cov.ut[j][i] = 0;
        } else if (j < i) {
            f->cov.ut[i][j] = 0;
        }
    }
    f->cov.d[i] = v;
}

/* The slave's attitude and velocity errors at a start from INS1's attitude C1: the slave is
 * C1 C_hat, so its attitude error is C1 mu plus an independent part e (INS1's own error, the
 * start's time mismatch). In the factors, x_phi = e + C1 x_mu: row i of phi holds C1's row times
 * mu's rows of U, D_phi = var(e); no other state's row refers to phi or dv (they come first). */
void ta_tx_open_slave(ta_tx *f, const ta_mat3 *c1)
{
    const ta_tx_config *c = &f->cfg;
    int i, j, k;
    for (i = 0; i < 3; ++i) {
        decouple(f, TA_TX_VEL + i, ta_tx_sq(c->init_vel_sigma_mps));
        for (j = i + 1; j < TA_NX; ++j) {
            ta_real u = 0;
            for (k = 0; k < 3; ++k) {
                const int m = TA_TX_MU + k;
                u += c1->m[i][k] * (j == m ? 1 : (j > m ? f->cov.ut[j][m] : 0));
            }
            f->cov.ut[j][TA_TX_PHI + i] = u;
        }
        f->cov.d[TA_TX_PHI + i] = ta_tx_sq(c->init_att_sigma_deg * DEG);
    }
}

void ta_tx_reopen_biases(ta_tx *f)
{
    int i;
    for (i = 0; i < 3; ++i) {
        decouple(f, TA_TX_BG + i, ta_tx_sq(f->cfg.gyro_bias_dph * DPH));
        decouple(f, TA_TX_BA + i, ta_tx_sq(f->cfg.accel_bias_mg * 1000 * UG));
    }
    decouple(f, TA_TX_EPS_U, f->var_max[TA_TX_EPS_U]);   /* INS1's heading error: anew */
}

void ta_tx_reopen_mounting(ta_tx *f)
{
    int i;
    for (i = 0; i < 3; ++i) {
        decouple(f, TA_TX_MU + i, ta_tx_sq(f->cfg.init_mis_sigma_deg * DEG));
        if (f->cfg.lever_sigma_m > 0) {
            decouple(f, TA_TX_LEV + i, ta_tx_sq(f->cfg.lever_sigma_m));
        }
    }
}

/* The slave's attitude and velocity errors re-opened where they stand (their initial variance
 * added, correlations kept: exact in UD form), for a test of a change: the slave itself kept,
 * for a turned slave's gyros saw the turn and its attitude is still right. */
void ta_tx_reopen_slave_errors(ta_tx *f)
{
    int i;
    for (i = 0; i < 3; ++i) {
        ta_ud_add_variance(&f->cov, TA_TX_PHI + i, ta_tx_sq(f->cfg.init_att_sigma_deg * DEG));
        ta_ud_add_variance(&f->cov, TA_TX_VEL + i, ta_tx_sq(f->cfg.init_vel_sigma_mps));
    }
}

void ta_tx_add_pending_noise(ta_tx *f)
{
    ta_ud_add_pending(&f->cov, f->q_pending);
    f->since_noise = 0;
}

void ta_tx_bound(ta_tx *f)
{
    f->count.bounded += ta_ud_bound(&f->cov, f->var_min, f->var_max);
}

/* The covariance over one sample: F has rows for phi and dv only (the biases, mu, dt and r are
 * constants), dynamic noise on phi, dv and the first gyro bias (TA_NY = 7 dynamic states),
 * the other biases' random walk added every NOISE_EVERY samples. */
void ta_tx_propagate(ta_tx *f, const ta_mat3 *c, const ta_real f_n[3], const ta_real w_in[3],
                     const ta_real w_cor[3], ta_real T)
{
    ta_sparse *F = &f->work.F;
    const ta_tx_config *cf = &f->cfg;
    const ta_real q_att = ta_tx_sq(cf->gyro_arw_dpsh * DEG / 60), q_vel = ta_tx_sq(cf->accel_vrw_ugpshz * UG),
                  q_bg = ta_tx_sq(cf->gyro_bias_rw_dph_sqrth * DPH / 60),
                  q_ba = ta_tx_sq(cf->accel_bias_rw_ug_sqrts * UG);
    ta_real qdt[TA_NY];
    int i, k;
    F->n = 0;
#define PUT(r_, c_, v_) (F->row[F->n] = (uint8_t)(r_), F->col[F->n] = (uint8_t)(c_), F->val[F->n++] = (v_))
    /* phi' = -[w_in x] phi - C dbg */
    PUT(0, 1, w_in[2]);  PUT(0, 2, -w_in[1]);
    PUT(1, 0, -w_in[2]); PUT(1, 2, w_in[0]);
    PUT(2, 0, w_in[1]);  PUT(2, 1, -w_in[0]);
    /* dv' = [f x] phi - [(2 w_ie + w_en) x] dv + C dba */
    PUT(3, 1, -f_n[2]); PUT(3, 2, f_n[1]);
    PUT(4, 0, f_n[2]);  PUT(4, 2, -f_n[0]);
    PUT(5, 0, -f_n[1]); PUT(5, 1, f_n[0]);
    PUT(3, 4, w_cor[2]);  PUT(3, 5, -w_cor[1]);
    PUT(4, 3, -w_cor[2]); PUT(4, 5, w_cor[0]);
    PUT(5, 3, w_cor[1]);  PUT(5, 4, -w_cor[0]);
    for (i = 0; i < 3; ++i) {
        for (k = 0; k < 3; ++k) {
            PUT(i, TA_TX_BG + k, -c->m[i][k]);
            PUT(3 + i, TA_TX_BA + k, c->m[i][k]);
        }
    }
#undef PUT
    TA_ASSERT(F->n <= TA_F_MAX);
    for (i = 0; i < 3; ++i) {
        qdt[TA_TX_PHI + i] = q_att * T;
        qdt[TA_TX_VEL + i] = q_vel * T;
    }
    qdt[TA_TX_BG] = q_bg * T;
    ta_ud_time_update(&f->cov, &f->work, F, T, qdt);
    f->q_pending[TA_TX_BG + 1] += q_bg * T;
    f->q_pending[TA_TX_BG + 2] += q_bg * T;
    for (i = 0; i < 3; ++i) {
        f->q_pending[TA_TX_BA + i] += q_ba * T;
    }
    if (cf->master_heading_sigma_deg > 0) {   /* 2 sigma^2 / tau, a Gauss-Markov's drive */
        f->q_pending[TA_TX_EPS_U] += 2 * ta_tx_sq(cf->master_heading_sigma_deg * DEG) /
                                     cf->master_heading_tau_s * T;
    }
    if (++f->since_noise >= NOISE_EVERY) {
        ta_tx_add_pending_noise(f);
    }
}
