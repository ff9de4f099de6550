/* What every room of the core checks values with: invariants (TA_ASSERT) and finiteness. */
#ifndef TWINALIGN_NUMERIC_H
#define TWINALIGN_NUMERIC_H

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

#endif
