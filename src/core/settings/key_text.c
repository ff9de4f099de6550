/* The configuration keys' text (twinalign/keys.h): the whole table with names, units and help
 * lines, what the "key = value" parser and --print-config use, and the configuration problems
 * worded. A firmware that parses no text does not link this file (keys.c holds the numbers). */
#include <stddef.h>

#include "settings/settings.h"
#include "twinalign/bus.h"
#include "twinalign/keys.h"
#include "twinalign/transfer.h"

/* An ECU build (TA_KEYS_NO_HELP) keeps the names and drops the help lines from its flash. */
#if defined(TA_KEYS_NO_HELP) && TA_KEYS_NO_HELP
#define HELP(s) ""
#else
#define HELP(s) s
#endif

#define ROW(name, group, kind, per, blob, off, unit, def, lo, hi, idef, ilo, ihi, names, help) \
    {name, group, kind, per, blob, off, unit, def, lo, hi, idef, ilo, ihi, names, HELP(help)},
#define FKEY(name, kind, per, blob, off, unit, def, lo, hi, idef, ilo, ihi, names, help) \
    ROW(name, TA_KEYS_FILTER, kind, per, blob, off, unit, def, lo, hi, idef, ilo, ihi, names, help)
#define BKEY(name, kind, per, blob, off, unit, def, lo, hi, idef, ilo, ihi, names, help) \
    ROW(name, TA_KEYS_BUS, kind, per, blob, off, unit, def, lo, hi, idef, ilo, ihi, names, help)
#define XKEY(name, kind, per, blob, off, unit, def, lo, hi, idef, ilo, ihi, names, help) \
    ROW(name, TA_KEYS_TRANSFER, kind, per, blob, off, unit, def, lo, hi, idef, ilo, ihi, names, help)
static const ta_key KEYS[] = {
#include "settings/key_rows.h"
};
#undef ROW
#undef FKEY
#undef BKEY
#undef XKEY
#undef HELP

#define NKEYS (sizeof KEYS / sizeof KEYS[0])

const ta_key *ta_keys(size_t *n)
{
    if (n != NULL) {
        *n = NKEYS;
    }
    return KEYS;
}

/* No strcmp: an ECU's library may use nothing of libc but memset and memcpy. */
static int same(const char *a, const char *b)
{
    while (*a != '\0' && *a == *b) {
        ++a;
        ++b;
    }
    return *a == *b;
}

const ta_key *ta_key_find(const char *name, int *ins)
{
    size_t i;
    int which = -1;
    if (name == NULL) {
        return NULL;
    }
    if (name[0] == 'i' && name[1] == 'n' && name[2] == 's' && (name[3] == '1' || name[3] == '2') &&
        name[4] == '.') {
        which = name[3] - '1';
        name += 5;
    }
    if (ins != NULL) {
        *ins = which;
    }
    for (i = 0; i < NKEYS; ++i) {
        if (same(KEYS[i].name, name)) {
            return which >= 0 && !KEYS[i].per_ins ? NULL : &KEYS[i];
        }
    }
    return NULL;
}

/* ta_key's numbers, for the walks of keys.c */
static ta_key_num num_of(const ta_key *k)
{
    ta_key_num n;
    n.kind = k->kind;
    n.per_ins = k->per_ins;
    n.blob = k->blob;
    n.offset = k->offset;
    n.def = k->def;
    n.lo = k->lo;
    n.hi = k->hi;
    n.idef = k->idef;
    n.ilo = k->ilo;
    n.ihi = k->ihi;
    return n;
}

size_t ta_key_value_size(const ta_key *k)
{
    return k == NULL ? 0 : ta_key_kind_size(k->kind);
}

const void *ta_key_field_const(const ta_key *k, const void *cfg, int ins)
{
    ta_key_num n;
    if (k == NULL || cfg == NULL) {
        return NULL;
    }
    n = num_of(k);
    return ta_key_num_field_const(&n, cfg, ins);
}

void *ta_key_field(const ta_key *k, void *cfg, int ins)
{
    ta_key_num n;
    if (k == NULL || cfg == NULL) {
        return NULL;
    }
    n = num_of(k);
    return ta_key_num_field(&n, cfg, ins);
}

int ta_key_in_range(const ta_key *k, const void *cfg, int ins)
{
    ta_key_num n;
    if (k == NULL || cfg == NULL) {
        return 0;
    }
    n = num_of(k);
    return ta_key_num_in_range(&n, cfg, ins);
}

int ta_keys_equal(int group, const void *a, const void *b)
{
    size_t i;
    if (a == NULL || b == NULL || group < TA_KEYS_FILTER || group > TA_KEYS_TRANSFER) {
        return 0;
    }
    for (i = 0; i < NKEYS; ++i) {
        if (KEYS[i].group == group) {
            const ta_key_num n = num_of(&KEYS[i]);
            if (!ta_key_num_same(&n, a, b)) {
                return 0;
            }
        }
    }
    return 1;
}

/* The name of the first key of group out of its range in cfg, or NULL (the table's order:
 * the one ta_init's check finds first). */
static const char *first_out_of_range(int group, const void *cfg)
{
    size_t i;
    int ins;
    for (i = 0; i < NKEYS; ++i) {
        if (KEYS[i].group == group) {
            for (ins = 0; ins <= (KEYS[i].per_ins ? 1 : 0); ++ins) {
                if (!ta_key_in_range(&KEYS[i], cfg, ins)) {
                    return KEYS[i].name;
                }
            }
        }
    }
    return NULL;
}

const char *ta_config_problem(const ta_config *c)
{
    const char *bad;
    if (c == NULL) {
        return "no configuration";
    }
    if ((bad = first_out_of_range(TA_KEYS_FILTER, c)) != NULL) {
        return bad;
    }
    if (ta_config_rule(c) != 0) {
        return "max_gap_s, rate_hz: max_gap_s is shorter than one epoch (1 / rate_hz)";
    }
    return NULL;
}

const char *ta_tx_config_problem(const ta_tx_config *c)
{
    const char *bad;
    if (c == NULL) {
        return "no configuration";
    }
    if ((bad = first_out_of_range(TA_KEYS_TRANSFER, c)) != NULL) {
        return bad;
    }
    if (ta_tx_config_rule(c) != 0) {
        return "tx.max_gap_s, tx.imu_rate_hz: max_gap_s is shorter than 1.5 IMU periods";
    }
    return NULL;
}

const char *ta_bus_config_problem(const ta_bus_config *c)
{
    static const char both[] = "bus.ins1_base, bus.ins2_base, bus.insN_id_offset, "
                               "bus.insN_profile: INS1's and INS2's IDs overlap";
    /* worded in ta_bus_config_rule's order */
    static const char *const rule[8] = {
        "bus.ins1_profile: not in this build (CMake TA_PROFILES)",
        "bus.ins2_profile: not in this build (CMake TA_PROFILES)",
        "bus.ins1_base, bus.ins1_id_offset, bus.extended: INS1's IDs do not fit in the ID width",
        "bus.ins2_base, bus.ins2_id_offset, bus.extended: INS2's IDs do not fit in the ID width",
        "bus.out_base, bus.extended: the nine output IDs do not fit in the ID width",
        both,
        "bus.ins1_base, bus.ins1_id_offset, bus.out_base: INS1's and the output IDs overlap",
        "bus.ins2_base, bus.ins2_id_offset, bus.out_base: INS2's and the output IDs overlap"};
    const char *bad;
    int r;
    if (c == NULL) {
        return "no configuration";
    }
    if ((bad = first_out_of_range(TA_KEYS_BUS, c)) != NULL) {
        return bad;
    }
    r = ta_bus_config_rule(c);
    return r == 0 ? NULL : rule[r - 1];
}
