/* The filter's keys (ta_config): their numbers from key_rows.h, and the rule between them. */
#include <stddef.h>

#include "settings/settings.h"

#define TA_ROWS_FILTER
#include "settings/key_numbers.h"

const ta_key_rows ta_filter_keys = {ROWS, sizeof ROWS / sizeof ROWS[0]};

int ta_config_rule(const ta_config *c)
{
    return c->max_gap_s * c->rate_hz < 1 ? 1 : 0;
}

int ta_config_valid(const ta_config *c)
{
    return c != NULL && ta_keys_first_bad(&ta_filter_keys, c) < 0 && ta_config_rule(c) == 0;
}
