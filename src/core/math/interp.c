#include "math/rotation.h"
#include "twinalign/twinalign.h"

ta_status ta_sample_interpolate(const ta_ins_sample *a, const ta_ins_sample *b, ta_real w,
                                ta_ins_sample *out)
{
    ta_mat3 ca, cb, d, e, c;
    ta_real phi[3], psi, theta, gamma, dlon;
    int i;
    if (a == NULL || b == NULL || out == NULL || !(w >= 0 && w <= 1)) {
        return TA_ERR_ARG;
    }
    ta_euler_to_dcm(-a->heading, a->pitch, a->roll, &ca);
    ta_euler_to_dcm(-b->heading, b->pitch, b->roll, &cb);
    ta_mat3_tmul(&ca, &cb, &d);            /* C_a^T C_b: body rotation from a to b */
    ta_dcm_to_rotvec(&d, phi);
    for (i = 0; i < 3; ++i) {
        phi[i] *= w;
    }
    ta_rotvec_to_dcm(phi, &e);
    ta_mat3_mul(&ca, &e, &c);              /* C_a exp(w log(C_a^T C_b)) */
    ta_dcm_to_euler(&c, &psi, &theta, &gamma);
    out->roll = gamma;
    out->pitch = theta;
    out->heading = -psi;
    if (out->heading < 0) {
        out->heading += 2 * TA_PI;
    }
    out->lat = a->lat + w * (b->lat - a->lat);
    dlon = ta_wrap_pi(b->lon - a->lon);
    out->lon = a->lon + w * dlon;
    out->alt = a->alt + w * (b->alt - a->alt);
    for (i = 0; i < 3; ++i) {
        out->vel[i] = a->vel[i] + w * (b->vel[i] - a->vel[i]);
    }
    return TA_OK;
}
