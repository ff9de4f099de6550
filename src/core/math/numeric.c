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
