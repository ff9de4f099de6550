/* Only the symbol sizes matter: nm -S reports sizeof(ta_filter), sizeof(ta_bus) and
 * sizeof(ta_tx) here. */
#include "twinalign/bus.h"
#include "twinalign/guide.h"
#include "twinalign/transfer.h"
#include "twinalign/twinalign.h"

char ta_probe_filter[sizeof(ta_filter)];
char ta_probe_bus[sizeof(ta_bus)];
char ta_probe_tx[sizeof(ta_tx)];
char ta_probe_guide[sizeof(ta_guide)];
