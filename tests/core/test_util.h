/* Shared helpers for the CMocka tests: tolerances that follow the scalar type. */
#ifndef TA_TEST_UTIL_H
#define TA_TEST_UTIL_H

#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <stdio.h>
#include <cmocka.h>

#include "twinalign/scalar.h"

/* Round-off scale of the build's scalar type, for tolerances of O(1) quantities. */
#define TA_TEST_TOL ((double)TA_REAL_EPS * 64.0)

#define assert_close(a, b, tol)                                                             \
    do {                                                                                    \
        const double a_ = (double)(a), b_ = (double)(b), t_ = (double)(tol);                \
        if (!(fabs(a_ - b_) <= t_)) {                                                       \
            print_error("%s = %.17g, %s = %.17g, |diff| %.3g > %.3g\n", #a, a_, #b, b_,     \
                        fabs(a_ - b_), t_);                                                 \
            fail();                                                                         \
        }                                                                                   \
    } while (0)

/* Deterministic noise in [-1, 1) (an LCG): data that do not fit the filter's model, the same
 * on every run. */
static inline double ta_test_wobble(uint32_t *s)
{
    *s = *s * 1664525u + 1013904223u;
    return (double)(*s >> 8) / 8388608.0 - 1.0;
}

#endif
