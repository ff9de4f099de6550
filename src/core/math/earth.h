/* WGS-84 quantities the error model needs (internal to the core). Pure, O(1). */
#ifndef TWINALIGN_EARTH_H
#define TWINALIGN_EARTH_H

#include "twinalign/scalar.h"

#define TA_WGS84_A TA_R(6378137.0)
#define TA_WGS84_E2 TA_R(6.69437999014132e-3)
#define TA_OMEGA_IE TA_R(7.292115e-5)

/** Meridian (rm) and prime-vertical (rn) radii of curvature [m] at latitude lat [rad]. */
void ta_earth_radii(ta_real lat, ta_real *rm, ta_real *rn);

/** WGS-84 normal gravity magnitude [m/s^2] at latitude lat [rad], height h [m]. */
ta_real ta_gravity(ta_real lat, ta_real h);

#endif
