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

#endif
