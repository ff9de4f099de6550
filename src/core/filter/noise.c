/* The filter's noise model: initial covariance, process noise, variance bounds and
 * measurement noise, derived from the sensor grades of its configuration. */
#include <string.h>

#include "filter/filter_internal.h"
#include "math/earth.h"
#include "math/nis.h"

#define DEG (TA_PI / 180)
#define DPH (DEG / 3600)                  /* deg/h -> rad/s */
#define DPSH (DEG / 60)                   /* deg/sqrt(h) -> rad/sqrt(s) */
#define UG (TA_R(9.80665e-6))             /* micro-g -> m/s^2 */

static ta_real sq(ta_real v)
{
    return v * v;
}

ta_real ta_var_ceiling(int i)
{
    if (i <= TA_X_VN) {
        return TA_R(1e4);
    } else if (i <= TA_X_PHI_U) {
        return sq(TA_R(10.0) * DEG);
    } else if (i <= TA_X_DLAT) {
        return sq(TA_R(1e4) / TA_WGS84_A);
    } else if (i <= TA_X_EPS_Z) {
        return sq(TA_R(10.0) * DPH);
    } else if (i <= TA_X_NAB_Z) {
        return sq(TA_R(1e4) * UG);
    } else if (i <= TA_X_MU_PSI) {
        return sq(TA_R(30.0) * DEG);
    } else if (i == TA_X_DT) {
        return TA_R(1.0);            /* (1 s)^2 */
    }
    return sq(TA_R(200.0));          /* lever arm, (200 m)^2 */
}

/* Process noise, variance bounds, measurement noise and (reset) the initial covariance from
 * the sensor grades. */
static void noise(ta_filter *f, int reset)
{
    const ta_config *c = &f->cfg;
    const ta_real eps0 = (sq(c->gyro_bias_dph[0]) + sq(c->gyro_bias_dph[1])) * sq(DPH);
    const ta_real nab0 = (sq(c->accel_bias_ug[0]) + sq(c->accel_bias_ug[1])) * sq(UG);
    const ta_real att0 = sq(c->init_att_sigma_arcsec * TA_ARCSEC);
    const ta_real mis0 = sq(c->init_mis_sigma_deg * DEG);
    const ta_real vel0 = sq(c->init_vel_sigma_mps);
    const ta_real pos0 = sq(TA_R(10.0) / TA_WGS84_A);   /* 10 m: the INSs start together */
    int i;
    if (reset) {
        memset(&f->cov, 0, sizeof f->cov);
    }
    for (i = 0; i < TA_NX; ++i) {
        const ta_real hi = ta_var_ceiling(i);
        ta_real p0, q, lo;
        if (i <= TA_X_VN) {
            p0 = vel0;
            q = (sq(c->accel_vrw_ugpshz[0]) + sq(c->accel_vrw_ugpshz[1])) * sq(UG);
            lo = TA_R(1e-14);
        } else if (i <= TA_X_PHI_U) {
            p0 = att0;
            q = (sq(c->gyro_arw_dpsh[0]) + sq(c->gyro_arw_dpsh[1])) * sq(DPSH);
            lo = sq(TA_R(1e-4) * TA_ARCSEC);
        } else if (i <= TA_X_DLAT) {
            p0 = pos0;
            q = 0;
            lo = TA_R(1e-24);
        } else if (i <= TA_X_EPS_Z) {
            p0 = eps0 > 0 ? eps0 : sq(TA_R(1e-4) * DPH);
            q = sq(c->gyro_bias_rw_dph_sqrth * DPH / 60);
            lo = sq(TA_R(1e-6) * DPH);
        } else if (i <= TA_X_NAB_Z) {
            p0 = nab0 > 0 ? nab0 : sq(TA_R(0.1) * UG);
            q = sq(c->accel_bias_rw_ug_sqrts * UG);
            lo = sq(TA_R(1e-3) * UG);
        } else if (i <= TA_X_MU_PSI) {
            p0 = mis0;
            q = 0;
            lo = sq(TA_R(1e-4) * TA_ARCSEC);
        } else if (i == TA_X_DT) {
            /* a state held at its configured value keeps the floor, and no measurement or
             * dynamics row touches it (measurement.c leaves it out of H when its sigma is 0):
             * it stays uncorrelated */
            lo = sq(TA_R(1e-7));      /* 0.1 us */
            p0 = c->time_offset_sigma_ms > 0 ? sq(c->time_offset_sigma_ms * TA_R(1e-3)) : lo;
            q = 0;
        } else {
            lo = sq(TA_R(1e-3));      /* 1 mm: no INS's reference point is known better */
            p0 = c->lever_sigma_m > 0 ? sq(c->lever_sigma_m) : lo;
            q = 0;
        }
        if (reset) {
            f->cov.ut[i][i] = 1;
            f->cov.d[i] = p0;
        }
        f->q_diag[i] = q;
        f->var_min[i] = lo;
        f->var_max[i] = hi;
    }
    f->r_e[0] = sq(c->vel_noise_mps);
    f->r_e[1] = sq(c->att_noise_arcsec * TA_ARCSEC);
}

void ta_set_noise(ta_filter *f)
{
    noise(f, 1);
}

void ta_noise_model(ta_filter *f)
{
    noise(f, 0);
}


int ta_noise_learnt(const ta_filter *f, int group)
{
    const ta_config *c = &f->cfg;
    return group == 0 ? c->vel_lsb_mps[0] == 0 && c->vel_lsb_mps[1] == 0
                      : c->att_lsb_arcsec[0] == 0 && c->att_lsb_arcsec[1] == 0;
}

ta_real ta_noise_in_use(const ta_filter *f, int group)
{
    return ta_nis_noise(&f->nis[group], f->r_e[group],
                        ta_noise_learnt(f, group) ? f->cfg.noise_learn_max : 1);
}
