/* What is read back from the filter: the estimate, its health, compensation, status names. */
#include <string.h>

#include "filter/filter_internal.h"
#include "filter/model.h"
#include "math/rotation.h"
#include "math/nis.h"
#include "math/ud.h"

int ta_filter_finite(const ta_filter *f)
{
    int i, j;
    for (i = 0; i < 4; ++i) {
        if (!ta_finite(f->q_hat[i])) {
            return 0;
        }
    }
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

int ta_initialised(const ta_filter *f)
{
    return f != NULL && f->initialised;
}

int ta_rebase_pending(const ta_filter *f)
{
    return f != NULL && f->rebase;
}

int64_t ta_time_shift(const ta_filter *f)
{
    return f == NULL ? 0 : f->shift_us;
}

const ta_config *ta_filter_config(const ta_filter *f)
{
    return f == NULL ? NULL : &f->cfg;
}

void ta_estimate_values(const ta_filter *f, ta_real angle[3], ta_real sigma[3], ta_real lever[3],
                        ta_real sigma_lever[3])
{
    ta_mat3 chat;
    ta_real psi, theta, gamma, j[3][3];
    int i, a, b;
    ta_estimate_dcm(f, &chat);
    ta_dcm_to_euler(&chat, &psi, &theta, &gamma);
    angle[0] = theta;
    angle[1] = gamma;
    angle[2] = psi;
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
            sigma[i] = v == v ? ta_sqrt(v > 0 ? v : 0) : v; /* a NaN stays NaN */
        }
    } else {
        for (i = 0; i < 3; ++i) {
            sigma[i] = ta_sqrt(ta_ud_element(&f->cov, TA_X_MU_THETA + i, TA_X_MU_THETA + i));
        }
    }
    for (i = 0; i < TA_N_LEV; ++i) {
        lever[i] = f->x[TA_X_LEV + i];
        sigma_lever[i] = f->cfg.lever_sigma_m > 0
                             ? ta_sqrt(ta_ud_element(&f->cov, TA_X_LEV + i, TA_X_LEV + i)) : 0;
    }
}

void ta_get_estimate(const ta_filter *f, ta_estimate *out)
{
    int i;
    if (f == NULL || out == NULL) {
        return;
    }
    memset(out, 0, sizeof *out);
    out->count = f->count;
    if (!f->initialised) {
        return;
    }
    out->t_us = f->t_last_us;
    ta_estimate_values(f, out->angle, out->sigma, out->lever, out->sigma_lever);
    out->time_offset = f->x[TA_X_DT] + ta_us_real(f->shift_us) * TA_R(1e-6);
    out->sigma_time_offset = f->cfg.time_offset_sigma_ms > 0
                                 ? ta_sqrt(ta_ud_element(&f->cov, TA_X_DT, TA_X_DT)) : 0;
    out->flags = TA_FLAG_INITIALISED;
    for (i = 0; i < 2; ++i) {
        out->nis[i] = f->nis[i].mean;
        out->gated_frac[i] = f->nis[i].gated_frac;
        out->noise[i] = ta_sqrt(ta_noise_in_use(f, i));
        if (f->nis[i].verdict & TA_NIS_OUT) {
            out->flags |= TA_FLAG_INCONSISTENT;
        }
        if (f->nis[i].verdict & TA_NIS_GATED) {
            out->flags |= TA_FLAG_GATED;
        }
    }
    if (f->chg.state == 1) {
        out->flags |= TA_FLAG_CHANGE_PENDING | TA_FLAG_INCONSISTENT;
    } else if (f->chg.state == 2) {
        out->flags |= TA_FLAG_MOUNT_CHANGED;
    }
    if (ta_filter_finite(f)) { /* not healthy: nothing may claim convergence */
        const int conv_time = out->sigma_time_offset < f->cfg.converged_time_offset_ms * TA_R(1e-3);
        const int unaligned = f->cfg.time_offset_sigma_ms > 0 && !conv_time &&
                              ta_us_real(f->t_last_us - f->t_start_us) * TA_R(1e-6) > f->cfg.unaligned_after_s;
        /* nor while the data disagree with the sigmas the flags would be read from, nor while
         * a changed mounting is estimated anew (change.c: until it re-converges) */
        const int trusted = !(out->flags & (TA_FLAG_INCONSISTENT | TA_FLAG_MOUNT_CHANGED));
        out->flags |= TA_FLAG_HEALTHY;
        if (conv_time && trusted) {
            out->flags |= TA_FLAG_CONV_TIME;
        }
        if (out->sigma_lever[0] < f->cfg.converged_lever_m && out->sigma_lever[1] < f->cfg.converged_lever_m &&
            out->sigma_lever[2] < f->cfg.converged_lever_m && trusted) {
            out->flags |= TA_FLAG_CONV_LEVER;
        }
        if (unaligned) {
            out->flags |= TA_FLAG_TIME_UNALIGNED;  /* and no misalignment axis converged */
        }
        for (i = 0; i < 3 && !unaligned && trusted; ++i) {
            if (out->sigma[i] < f->cfg.converged_sigma_arcsec * TA_ARCSEC) {
                out->flags |= (uint32_t)TA_FLAG_CONV_THETA << i;
            }
        }
    }
    for (i = 0; i < 3; ++i) {
        if (!ta_finite(out->angle[i]) || !ta_finite(out->sigma[i])) {
            /* never a NaN as an estimate: nothing known, and said so */
            out->angle[0] = out->angle[1] = out->angle[2] = 0;
            out->sigma[0] = out->sigma[1] = out->sigma[2] = TA_PI;
            out->flags = TA_FLAG_INITIALISED;
            break;
        }
    }
    {
        ta_real sum = out->time_offset + out->sigma_time_offset;
        for (i = 0; i < TA_N_LEV; ++i) {
            sum += out->lever[i] + out->sigma_lever[i];
        }
        if (!ta_finite(sum)) {  /* the same for the timing and lever states */
            out->time_offset = 0;
            out->sigma_time_offset = 1;
            for (i = 0; i < TA_N_LEV; ++i) {
                out->lever[i] = 0;
                out->sigma_lever[i] = 100;
            }
            out->flags = TA_FLAG_INITIALISED;
        }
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
    ta_attitude_dcm(ins2, &c2);
    ta_estimate_dcm(f, &chat);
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
    }
    return "unknown status";
}
