/*
 * twinalign scalar type: one type for the whole core, chosen at build time.
 *
 * Define TA_USE_FLOAT=1 for float (ECUs with a single-precision FPU), otherwise double.
 * The build compiles the core once per type (twinalign_core_float, twinalign_core_double)
 * so that every test runs in both.
 */
#ifndef TWINALIGN_SCALAR_H
#define TWINALIGN_SCALAR_H

#include <math.h>

#if defined(TA_USE_FLOAT) && TA_USE_FLOAT
typedef float ta_real;
#define TA_R(x) ((float)(x))
#define ta_sin sinf
#define ta_cos cosf
#define ta_atan2 atan2f
#define ta_sqrt sqrtf
#define ta_fabs fabsf
#define ta_floor floorf
#define TA_REAL_EPS 1.1920929e-7f
#else
typedef double ta_real;
#define TA_R(x) ((double)(x))
#define ta_sin sin
#define ta_cos cos
#define ta_atan2 atan2
#define ta_sqrt sqrt
#define ta_fabs fabs
#define ta_floor floor
#define TA_REAL_EPS 2.220446049250313e-16
#endif

#define TA_PI TA_R(3.14159265358979323846)
/** One arcsecond in radians. */
#define TA_ARCSEC TA_R(4.84813681109535993590e-6)

#endif /* TWINALIGN_SCALAR_H */
