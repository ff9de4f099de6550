/* Only its symbol size matters: nm -S reports sizeof(ta_filter) for this target. */
#include "twinalign/twinalign.h"

char ta_probe_filter[sizeof(ta_filter)];
