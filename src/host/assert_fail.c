/* The host's TA_ASSERT hook (twinalign.h, "Invariants"): a broken invariant is a bug; stop. */
#include <stdio.h>
#include <stdlib.h>

void ta_assert_failed(const char *file, int line, const char *expr);

void ta_assert_failed(const char *file, int line, const char *expr)
{
    fprintf(stderr, "twinalign: invariant broken at %s:%d: %s\n", file, line, expr);
    abort();
}
