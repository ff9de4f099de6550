#include "math/numeric.h"

int ta_finite(ta_real v)
{
    /* no isfinite(): freestanding builds may lack it; NaN fails v == v, Inf fails the bound */
    return v == v && v <= TA_R(3.0e38) && v >= TA_R(-3.0e38);
}

int64_t ta_span_us(ta_real us)
{
    /* 2147483520 is the largest float below 2^31: comparing against it keeps the cast in range
     * in both scalar types */
    if (!(us < TA_R(2147483520.0))) {
        return us == us ? INT32_MAX : 0;
    }
    if (!(us > TA_R(-2147483520.0))) {
        return INT32_MIN + 1;
    }
    return (int64_t)(int32_t)us;
}

ta_real ta_us_real(int64_t us)
{
    uint32_t lo;
    if (us >= INT32_MIN && us <= INT32_MAX) {
        return (ta_real)(int32_t)us;
    }
    lo = (uint32_t)((uint64_t)us & 0xFFFFFFFFu);
    /* us - lo is a multiple of 2^32: the division is exact, a shift, no call */
    return (ta_real)(int32_t)((us - (int64_t)lo) / INT64_C(4294967296)) * TA_R(4294967296.0) +
           (ta_real)lo;
}

static uint64_t div_u16(uint64_t u, uint32_t n, uint32_t *rem)
{
    uint64_t q = 0;
    uint32_t r = 0;
    int shift;
    for (shift = 48; shift >= 0; shift -= 16) {
        /* r < n < 2^16: the partial dividend fits 32 bits, its quotient digit 16 */
        const uint32_t cur = (r << 16) | (uint32_t)((u >> shift) & 0xFFFFu);
        q |= (uint64_t)(cur / n) << shift;
        r = cur % n;
    }
    *rem = r;
    return q;
}

int64_t ta_div_floor(int64_t a, uint32_t n, uint32_t *rem)
{
    uint32_t r;
    int64_t q;
    TA_ASSERT(n > 0 && n < 65536u);
    if (n == 0 || n >= 65536u) {
        if (rem) {
            *rem = 0;
        }
        return 0;
    }
    if (a >= 0) {
        q = (int64_t)div_u16((uint64_t)a, n, &r);
    } else {
        /* floor(a / n) = -(floor((-a - 1) / n)) - 1, written so that INT64_MIN does not overflow */
        q = -(int64_t)div_u16((uint64_t)(-(a + 1)), n, &r) - 1;
        r = n - 1 - r;
    }
    if (rem) {
        *rem = r;
    }
    return q;
}
