/* What the transfer filter reports: its estimate and status, the slave's biases, INS2's
 * attitude in INS1's body frame, and whether all of it is finite. */
#include <string.h>

#include "math/numeric.h"
#include "math/nis.h"
#include "math/rotation.h"
#include "transfer/transfer_internal.h"

int ta_tx_finite(const ta_tx *f)
{
    int i, j;
    for (i = 0; i < 4; ++i) {
        if (!ta_finite(f->q[i]) || !ta_finite(f->q_mis[i])) {
            return 0;
        }
    }
    for (i = 0; i < NX; ++i) {
        if (!(f->cov.d[i] > 0) || !ta_finite(f->cov.d[i]) || !ta_finite(f->x[i])) {
            return 0;
        }
        for (j = 0; j < NX; ++j) {
            if (!ta_finite(f->cov.ut[i][j])) {
                return 0;
            }
        }
    }
    for (i = 0; i < 3; ++i) {
        if (!ta_finite(f->v[i]) || !ta_finite(f->bg[i]) || !ta_finite(f->ba[i]) ||
            !ta_finite(f->lever[i])) {
            return 0;
        }
    }
    return ta_finite(f->dt);
}

int ta_tx_estimate(const ta_tx *f, ta_estimate *out)
{
    ta_mat3 cm;
    ta_real psi, theta, gamma, conv;
    int i, trusted;
    if (f == NULL || out == NULL) {
        return TA_ERR_ARG;
    }
    memset(out, 0, sizeof *out);
    out->t_us = f->t_fused_us;
    /* the dual-INS counters' meaning, from the transfer filter's own */
    out->count.used = f->count.fused;
    out->count.gated = f->count.gated;
    out->count.updates = f->count.updates;
    out->count.inconsistent = f->count.inconsistent;
    out->count.resets = f->count.reopened;
    out->count.rejected_input = f->count.rejected;
    out->count.mount_changes = f->count.mount_changes;
    out->count.ins_jumps = f->count.ins_jumps;
    if (!ta_tx_finite(f)) {
        for (i = 0; i < 3; ++i) {
            out->sigma[i] = TA_PI;
        }
        if (f->count.fused > 0) {
            out->flags |= TA_FLAG_INITIALISED;
        }
        return TA_OK;
    }
    out->flags |= TA_FLAG_HEALTHY;
    for (i = 0; i < 2; ++i) {
        out->nis[i] = f->nis[i].mean;
        out->gated_frac[i] = f->nis[i].gated_frac;
        out->noise[i] = ta_sqrt(ta_nis_noise(&f->nis[i], i == 0 ? ta_tx_sq(f->cfg.vel_noise_mps)
                                                          : ta_tx_sq(f->cfg.att_noise_arcsec * TA_ARCSEC),
                                             f->cfg.noise_learn_max));
        out->flags |= (f->nis[i].verdict & TA_NIS_OUT) ? (uint32_t)TA_FLAG_INCONSISTENT : 0u;
        out->flags |= (f->nis[i].verdict & TA_NIS_GATED) ? (uint32_t)TA_FLAG_GATED : 0u;
    }
    if (f->chg.state == 1) {   /* a jump being told apart (change.c) */
        out->flags |= TA_FLAG_CHANGE_PENDING | TA_FLAG_INCONSISTENT;
    } else if (f->chg.state == 2) {
        out->flags |= TA_FLAG_MOUNT_CHANGED;
    }
    trusted = !(out->flags & (TA_FLAG_INCONSISTENT | TA_FLAG_MOUNT_CHANGED));
    ta_quat_to_dcm(f->q_mis, &cm);
    ta_dcm_to_euler(&cm, &psi, &theta, &gamma);
    out->angle[0] = theta;
    out->angle[1] = gamma;
    out->angle[2] = psi;
    conv = f->cfg.converged_sigma_arcsec * TA_ARCSEC;
    for (i = 0; i < 3; ++i) {
        const ta_real pm = ta_tx_var(f, TA_TX_MU + i), pl = ta_tx_var(f, TA_TX_LEV + i);
        out->sigma[i] = ta_sqrt(pm > 0 ? pm : 0);
        out->lever[i] = f->lever[i];
        out->sigma_lever[i] = f->cfg.lever_sigma_m > 0 ? ta_sqrt(pl > 0 ? pl : 0) : 0;
    }
    out->time_offset = f->dt + ta_us_real(f->shift_us) * TA_R(1e-6);
    {
        const ta_real pt = ta_tx_var(f, TA_TX_DT);
        out->sigma_time_offset = f->cfg.time_offset_sigma_ms > 0 ? ta_sqrt(pt > 0 ? pt : 0) : 0;
    }
    {   /* the clocks not found (the coarse search undecided, or dt not converged), or the
           slave's orientation not, this long: the streams could not be aligned, and nothing can
           be trusted */
        const int estimated = f->cfg.time_offset_sigma_ms > 0;
        const int conv_time = out->sigma_time_offset < f->cfg.converged_time_offset_ms * TA_R(1e-3);
        const int unoriented = f->orient.state == TA_TX_ORIENT_SEARCHING;
        if (unoriented) {   /* a mounting not yet seen in the data: nothing on top of it, and
                               no sigma that the fine filter's linearisation about the nominal
                               would give (a slave turned 90 deg read 3 deg) */
            out->flags |= TA_FLAG_UNORIENTED;
            trusted = 0;
            for (i = 0; i < 3; ++i) {
                out->sigma[i] = TA_PI;
            }
        }
        if (((estimated && (f->coarse.state != TA_COARSE_FOUND || !conv_time)) || unoriented) &&
            f->have_first &&
            ta_us_real(f->t_fused_us - f->t_first_us) * TA_R(1e-6) > f->cfg.unaligned_after_s) {
            out->flags |= TA_FLAG_TIME_UNALIGNED;
            trusted = 0;
        }
    }
    if (!trusted) {  /* the data disagree with the sigmas the flags would be read from */
        out->flags |= f->count.fused > 0 ? (uint32_t)TA_FLAG_INITIALISED : 0u;
        return TA_OK;
    }
    if (f->count.fused > 0) {
        out->flags |= TA_FLAG_INITIALISED;
        for (i = 0; i < 3; ++i) {
            if (out->sigma[i] < conv) {
                out->flags |= (uint32_t)TA_FLAG_CONV_THETA << i;
            }
        }
    }
    if (f->cfg.time_offset_sigma_ms == 0 ||
        out->sigma_time_offset < f->cfg.converged_time_offset_ms * TA_R(1e-3)) {
        out->flags |= TA_FLAG_CONV_TIME;
    }
    if (f->cfg.lever_sigma_m == 0 ||
        (out->sigma_lever[0] < f->cfg.converged_lever_m &&
         out->sigma_lever[1] < f->cfg.converged_lever_m &&
         out->sigma_lever[2] < f->cfg.converged_lever_m)) {
        out->flags |= TA_FLAG_CONV_LEVER;
    }
    return TA_OK;
}

int64_t ta_tx_time_shift(const ta_tx *f)
{
    return f == NULL ? 0 : f->shift_us;
}

int ta_tx_biases(const ta_tx *f, ta_real bg[3], ta_real sigma_bg[3], ta_real ba[3],
                 ta_real sigma_ba[3])
{
    int i;
    if (f == NULL || bg == NULL || sigma_bg == NULL || ba == NULL || sigma_ba == NULL) {
        return TA_ERR_ARG;
    }
    for (i = 0; i < 3; ++i) {
        const ta_real pg = ta_tx_var(f, TA_TX_BG + i), pa = ta_tx_var(f, TA_TX_BA + i);
        bg[i] = f->bg[i];
        ba[i] = f->ba[i];
        sigma_bg[i] = ta_sqrt((pg > 0 ? pg : 0) + ta_tx_sq(f->cfg.master_gyro_bias_dph * DPH));
        sigma_ba[i] = ta_sqrt((pa > 0 ? pa : 0) + ta_tx_sq(f->cfg.master_accel_bias_ug * UG));
        if (f->orient.state == TA_TX_ORIENT_SEARCHING) {   /* fitted to a slave maybe turned */
            sigma_bg[i] = 1;
            sigma_ba[i] = 10;
        }
    }
    return TA_OK;
}

int ta_tx_attitude(const ta_tx *f, ta_real *roll, ta_real *pitch, ta_real *heading)
{
    ta_mat3 c2, cm, c1;
    ta_real psi, theta, gamma;
    if (f == NULL || roll == NULL || pitch == NULL || heading == NULL || !f->started) {
        return TA_ERR_ARG;
    }
    ta_quat_to_dcm(f->q, &c2);
    ta_quat_to_dcm(f->q_mis, &cm);
    ta_mat3_mult(&c2, &cm, &c1);
    ta_dcm_to_euler(&c1, &psi, &theta, &gamma);
    *roll = gamma;
    *pitch = theta;
    *heading = psi > 0 ? 2 * TA_PI - psi : -psi;
    return TA_OK;
}
