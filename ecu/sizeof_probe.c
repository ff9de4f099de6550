/* Only the symbol sizes matter: nm -S reports sizeof(ta_filter) and sizeof(ta_bus) here. */
#include "twinalign/bus.h"
#include "twinalign/twinalign.h"

char ta_probe_filter[sizeof(ta_filter)];
char ta_probe_bus[sizeof(ta_bus)];
