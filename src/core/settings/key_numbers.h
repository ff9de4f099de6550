/*
 * One group's rows of key_rows.h as numbers: ROWS[], a ta_key_num per key of the group the
 * includer picks by defining TA_ROWS_FILTER, TA_ROWS_BUS or TA_ROWS_TRANSFER (filter_keys.c,
 * bus_keys.c, tx_keys.c). No include guard: each group's file expands it once.
 */
#define TA_KEY_NUM(name, kind, per, blob, off, unit, def, lo, hi, idef, ilo, ihi, names, help) \
    {kind, per, blob, off, def, lo, hi, idef, ilo, ihi},
#define TA_KEY_SKIP(...)
#if defined(TA_ROWS_FILTER)
#define FKEY TA_KEY_NUM
#else
#define FKEY TA_KEY_SKIP
#endif
#if defined(TA_ROWS_BUS)
#define BKEY TA_KEY_NUM
#else
#define BKEY TA_KEY_SKIP
#endif
#if defined(TA_ROWS_TRANSFER)
#define XKEY TA_KEY_NUM
#else
#define XKEY TA_KEY_SKIP
#endif
static const ta_key_num ROWS[] = {
#include "settings/key_rows.h"
};
#undef FKEY
#undef BKEY
#undef XKEY
#undef TA_KEY_NUM
#undef TA_KEY_SKIP
