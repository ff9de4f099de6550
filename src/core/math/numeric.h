/* What every room of the core checks values with: invariants (TA_ASSERT) and finiteness. */
#ifndef TWINALIGN_NUMERIC_H
#define TWINALIGN_NUMERIC_H

#include <stdint.h>

#include "twinalign/scalar.h"

/* TA_ASSERT(cond): an invariant the code relies on (twinalign.h, "Invariants"). */
#if defined(TA_ENABLE_ASSERT) && TA_ENABLE_ASSERT
void ta_assert_failed(const char *file, int line, const char *expr);
#define TA_ASSERT(c) ((c) ? (void)0 : ta_assert_failed(__FILE__, __LINE__, #c))
#else
#define TA_ASSERT(c) ((void)0)
#endif

/** Nonzero if v is neither NaN nor infinite (no isfinite(): freestanding builds). O(1). */
int ta_finite(ta_real v);

/** A short time span [us] from ta_real, truncated toward zero and clamped to +-(2^31 - 1)
 * (36 minutes; every caller's span is far shorter). Through int32_t because a float-to-int64
 * conversion is a libgcc call on a 32-bit target that works in double (__aeabi_f2lz), which
 * would put soft-float double into a float firmware's step; float-to-int32 is one VCVT. O(1). */
int64_t ta_span_us(ta_real us);

/** A time or span [us] as ta_real: through int32_t within +-(2^31 - 1) (one VCVT; the value
 * the direct cast gives), beyond as high * 2^32 + low word (exact in double up to 2^53). A direct
 * int64-to-real cast is a soft-float libgcc call on a 32-bit target (__aeabi_l2f, 0.5 KB, or
 * __aeabi_l2d). O(1). */
ta_real ta_us_real(int64_t us);

/** floor(a / n) for 0 < n < 2^16, and a - n * floor(a / n) (in [0, n)) in *rem if rem is not
 * NULL. Long division in 16-bit digits with 32-bit operations: a 64-bit division is a libgcc
 * call on a 32-bit target (__aeabi_ldivmod and __udivmoddi4, 0.9 KB) that the step would link
 * for a few divisions by small numbers (a bin width, a count, 1000). n outside the range:
 * returns 0 (TA_ASSERT). O(1). */
int64_t ta_div_floor(int64_t a, uint32_t n, uint32_t *rem);

#endif
