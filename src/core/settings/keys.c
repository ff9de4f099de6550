/* The walks over the configuration keys' numbers (settings.h): defaults, ranges, equality. The
 * rows are each group's file's (filter_keys.c, bus_keys.c, tx_keys.c), from key_rows.h, without
 * their text (key_text.c), so that a firmware that parses no text carries no names. */
#include <stddef.h>

#include "math/numeric.h"
#include "settings/settings.h"

size_t ta_key_kind_size(int kind)
{
    switch (kind) {
    case TA_KEY_REAL: return sizeof(ta_real);
    case TA_KEY_ENUM: /* an int, like a flag */
    case TA_KEY_FLAG: return sizeof(int);
    default: return sizeof(uint32_t);
    }
}

const void *ta_key_num_field_const(const ta_key_num *k, const void *cfg, int ins)
{
    return (const char *)cfg + k->offset + (k->per_ins && ins > 0 ? ta_key_kind_size(k->kind) : 0u);
}

void *ta_key_num_field(const ta_key_num *k, void *cfg, int ins)
{
    return (char *)cfg + k->offset + (k->per_ins && ins > 0 ? ta_key_kind_size(k->kind) : 0u);
}

/* The value of an integer-like key as uint32_t (negative enums and flags read as huge). */
static uint32_t get_u32(const ta_key_num *k, const void *p)
{
    switch (k->kind) {
    case TA_KEY_ENUM: /* a negative value becomes out of range */
    case TA_KEY_FLAG: {
        const int v = *(const int *)p;
        return v < 0 ? 0xFFFFFFFFu : (uint32_t)v;
    }
    default: return *(const uint32_t *)p;
    }
}

int ta_key_num_in_range(const ta_key_num *k, const void *cfg, int ins)
{
    const void *p = ta_key_num_field_const(k, cfg, ins);
    if (k->kind == TA_KEY_REAL) {
        const ta_real v = *(const ta_real *)p;
        return ta_finite(v) && v >= k->lo && v <= k->hi;
    } else {
        const uint32_t v = get_u32(k, p);
        return (k->kind == TA_KEY_HZ && v == 0) || (v >= k->ilo && v <= k->ihi);
    }
}

void ta_keys_default(const ta_key_rows *rows, void *cfg)
{
    const ta_key_num *k = rows->row;
    const size_t n = rows->n;
    size_t i;
    int ins;
    for (i = 0; i < n; ++i) {
        for (ins = 0; ins <= (k[i].per_ins ? 1 : 0); ++ins) {
            void *p = ta_key_num_field(&k[i], cfg, ins);
            switch (k[i].kind) {
            case TA_KEY_REAL: *(ta_real *)p = k[i].def; break;
            case TA_KEY_ENUM:
            case TA_KEY_FLAG: *(int *)p = (int)k[i].idef; break;
            default: *(uint32_t *)p = k[i].idef; break;
            }
        }
    }
}

int ta_key_num_same(const ta_key_num *k, const void *a, const void *b)
{
    int ins;
    for (ins = 0; ins <= (k->per_ins ? 1 : 0); ++ins) {
        const void *x = ta_key_num_field_const(k, a, ins), *y = ta_key_num_field_const(k, b, ins);
        if (k->kind == TA_KEY_REAL ? *(const ta_real *)x != *(const ta_real *)y
                                   : get_u32(k, x) != get_u32(k, y)) {
            return 0;
        }
    }
    return 1;
}

int ta_keys_first_bad(const ta_key_rows *rows, const void *cfg)
{
    const ta_key_num *k = rows->row;
    const size_t n = rows->n;
    size_t i;
    int which;
    for (i = 0; i < n; ++i) {
        for (which = 0; which <= (k[i].per_ins ? 1 : 0); ++which) {
            if (!ta_key_num_in_range(&k[i], cfg, which)) {
                return (int)i;
            }
        }
    }
    return -1;
}
