#include "math/numeric.h"

int ta_finite(ta_real v)
{
    /* no isfinite(): freestanding builds may lack it; NaN fails v == v, Inf fails the bound */
    return v == v && v <= TA_R(3.0e38) && v >= TA_R(-3.0e38);
}
