/* The filter's configuration: its defaults and its validation, both from the key table. */
#include <string.h>

#include "settings/settings.h"

void ta_config_default(ta_config *cfg)
{
    if (cfg == NULL) {
        return;
    }
    memset(cfg, 0, sizeof *cfg);
    ta_keys_default(&ta_filter_keys, cfg);
}
