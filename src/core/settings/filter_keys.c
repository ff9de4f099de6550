/* The filter's keys (ta_config): their numbers from key_rows.h, and the rule between them. */
#include <stddef.h>

#include "settings/settings.h"

#define FKEY(name, kind, per, blob, off, unit, def, lo, hi, idef, ilo, ihi, names, help) \
    {kind, per, blob, off, def, lo, hi, idef, ilo, ihi},
#define BKEY(name, kind, per, blob, off, unit, def, lo, hi, idef, ilo, ihi, names, help)
#define XKEY(name, kind, per, blob, off, unit, def, lo, hi, idef, ilo, ihi, names, help)
static const ta_key_num ROWS[] = {
#include "settings/key_rows.h"
};
#undef FKEY
#undef BKEY
#undef XKEY

const ta_key_rows ta_filter_keys = {ROWS, sizeof ROWS / sizeof ROWS[0]};

int ta_config_rule(const ta_config *c)
{
    return c->max_gap_s * c->rate_hz < 1 ? 1 : 0;
}

int ta_config_valid(const ta_config *c)
{
    int ins;
    return c != NULL && ta_keys_first_bad(&ta_filter_keys, c, &ins) < 0 && ta_config_rule(c) == 0;
}
