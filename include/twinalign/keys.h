/*
 * twinalign configuration keys: one table for the filter's (ta_config) and the bus layer's
 * (ta_bus_config) settings. It drives the defaults (ta_config_default, ta_bus_config_default),
 * the validation (ta_init, ta_bus_init, ta_config_problem), the state blob's configuration
 * fields (ta_save, ta_restore) and, on a host, the "key = value" parser and --print-config.
 * Adding a setting is one row here (src/core/settings/keys.c) plus the code that uses it.
 *
 * Names. Filter keys are the ta_config field names ("rate_hz"); a per-INS key has two values,
 * INS1's and INS2's, written "ins1.NAME" and "ins2.NAME" ("NAME" alone sets both). Bus keys
 * start with "bus." ("bus.ins1_base"), the transfer-alignment filter's with "tx."
 * ("tx.gyro_bias_dph", twinalign/transfer.h).
 *
 * Kinds and the units the text form uses:
 *   TA_KEY_REAL   a ta_real in the unit the row names; range [lo, hi]
 *   TA_KEY_UINT   a uint32_t, whole numbers in [ilo, ihi]
 *   TA_KEY_ENUM   an int: one of the row's names ("dcm|paper"), index in [ilo, ihi]
 *   TA_KEY_FLAG   an int, 0 or 1
 *   TA_KEY_ID     a uint32_t CAN identifier (printed in hex); [ilo, ihi], bus rules on top
 *   TA_KEY_MS     a uint32_t held in microseconds, written in milliseconds; [ilo, ihi] us
 *   TA_KEY_HZ     a uint32_t period held in microseconds, written as a rate in Hz; 0 = never;
 *                 otherwise [ilo, ihi] us
 *
 * Everything here is const data and O(number of keys); no heap, no I/O.
 */
#ifndef TWINALIGN_KEYS_H
#define TWINALIGN_KEYS_H

#include <stddef.h>
#include <stdint.h>

#include "twinalign/bus.h"
#include "twinalign/twinalign.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
    TA_KEY_REAL = 0,
    TA_KEY_UINT,
    TA_KEY_ENUM,
    TA_KEY_FLAG,
    TA_KEY_ID,
    TA_KEY_MS,
    TA_KEY_HZ
} ta_key_kind;

/** Which structure a key lives in. */
typedef enum {
    TA_KEYS_FILTER = 0, /**< ta_config */
    TA_KEYS_BUS = 1,    /**< ta_bus_config */
    TA_KEYS_TRANSFER = 2 /**< ta_tx_config (twinalign/transfer.h), keys "tx.NAME" */
} ta_key_group;

/** One configuration key. */
typedef struct {
    const char *name;    /**< as written in a config file; bus keys with their "bus." */
    uint8_t group;       /**< ta_key_group */
    uint8_t kind;        /**< ta_key_kind */
    uint8_t per_ins;     /**< nonzero: two values (INS1, INS2) at offset, consecutive */
    uint8_t blob;        /**< position in the state blob's configuration (1..), 0 = not saved */
    uint16_t offset;     /**< offsetof the field in its structure */
    const char *unit;    /**< of the text form ("" for none) */
    ta_real def, lo, hi; /**< TA_KEY_REAL: default and valid range (inclusive) */
    uint32_t idef, ilo, ihi; /**< other kinds: default and range, in the field's own unit */
    const char *names;   /**< TA_KEY_ENUM: the values' names, '|'-separated, in order */
    const char *help;    /**< one line for --print-config */
} ta_key;

/** The table: *n receives the number of keys (n may be NULL). Never NULL. O(1). */
const ta_key *ta_keys(size_t *n);

/** The key named name ("rate_hz", "ins2.gyro_bias_dph", "bus.ins1_base"), or NULL. With an
 * "insN." prefix, *ins receives 0 or 1 (the key must be per-INS); without one, -1 (ins may be
 * NULL). O(keys). */
const ta_key *ta_key_find(const char *name, int *ins);

/** Address of a key's value (the INS's for a per-INS key; ins < 0 gives INS1's) in the
 * structure of its group: cfg is a ta_config or a ta_bus_config. NULL if k or cfg is NULL. */
void *ta_key_field(const ta_key *k, void *cfg, int ins);
const void *ta_key_field_const(const ta_key *k, const void *cfg, int ins);

/** Bytes of one value of k in its structure (a per-INS key has two). O(1). */
size_t ta_key_value_size(const ta_key *k);

/** Nonzero if the value of k (of INS ins) in cfg is within the key's range. */
int ta_key_in_range(const ta_key *k, const void *cfg, int ins);

/** Nonzero if a and b (both of k's group) hold the same value of every key of that group. */
int ta_keys_equal(int group, const void *a, const void *b);

/**
 * First problem of a whole filter configuration, or NULL if it is valid: each key within its
 * range (then the problem is the key's name), then the rules between keys (a sentence naming
 * them). A static string. O(keys). ta_init accepts cfg exactly when this is NULL.
 */
const char *ta_config_problem(const ta_config *cfg);

/** The same for a bus configuration (ranges, then: IDs of the three groups of six must not
 * overlap and must fit in 11 or 29 bits). ta_bus_init accepts it exactly when this is NULL. */
const char *ta_bus_config_problem(const ta_bus_config *cfg);

#ifdef __cplusplus
}
#endif

#endif /* TWINALIGN_KEYS_H */
