#include "math/earth.h"

void ta_earth_radii(ta_real lat, ta_real *rm, ta_real *rn)
{
    const ta_real s = ta_sin(lat);
    const ta_real w = 1 - TA_WGS84_E2 * s * s;
    *rn = TA_WGS84_A / ta_sqrt(w);
    *rm = *rn * (1 - TA_WGS84_E2) / w;
}

ta_real ta_gravity(ta_real lat, ta_real h)
{
    /* Somigliana with the second-order height correction (same as tools/twinalign/earth.py) */
    const ta_real s2 = ta_sin(lat) * ta_sin(lat);
    const ta_real g0 = TA_R(9.7803253359) * (1 + TA_R(0.00193185265241) * s2) /
                       ta_sqrt(1 - TA_WGS84_E2 * s2);
    const ta_real f = TA_R(1.0 / 298.257223563);
    const ta_real m = TA_R(0.00344978650684);
    return g0 * (1 - 2 / TA_WGS84_A * (1 + f + m - 2 * f * s2) * h +
                 3 * h * h / (TA_WGS84_A * TA_WGS84_A));
}
