/* The key table's walks that the other rooms use (keys.c: the numbers; key_text.c: the names
 * and the messages of twinalign/keys.h, linked only where text is parsed or printed). */
#ifndef TWINALIGN_SETTINGS_H
#define TWINALIGN_SETTINGS_H

#include <stddef.h>
#include <stdint.h>

#include "twinalign/keys.h"
#include "twinalign/transfer.h"

/** A key's numbers: the columns of ta_key without its text (settings/key_rows.h has both). */
typedef struct {
    uint8_t kind, per_ins, blob; /* ta_key_kind; two values (INS1, INS2); place in the blob */
    uint16_t offset;             /* offsetof the field in its group's structure */
    ta_real def, lo, hi;         /* TA_KEY_REAL: default and valid range (inclusive) */
    uint32_t idef, ilo, ihi;     /* other kinds: the same in the field's own unit */
} ta_key_num;

/** One group's rows, in the order of ta_keys(). Each group's in its own file (filter_keys.c,
 * bus_keys.c, tx_keys.c): a firmware links the groups it configures. */
typedef struct {
    const ta_key_num *row;
    size_t n;
} ta_key_rows;

extern const ta_key_rows ta_filter_keys; /* TA_KEYS_FILTER */
extern const ta_key_rows ta_bus_keys;    /* TA_KEYS_BUS */
extern const ta_key_rows ta_tx_keys;     /* TA_KEYS_TRANSFER */

/** Address of row k's value (the INS's for a per-INS key; ins < 0 gives INS1's) in cfg. O(1). */
void *ta_key_num_field(const ta_key_num *k, void *cfg, int ins);
const void *ta_key_num_field_const(const ta_key_num *k, const void *cfg, int ins);

/** Bytes of one value of a key of kind (ta_key_kind). O(1). */
size_t ta_key_kind_size(int kind);

/** Nonzero if row k's value (of INS ins) in cfg is within its range. O(1). */
int ta_key_num_in_range(const ta_key_num *k, const void *cfg, int ins);

/** Every key of the rows in cfg to its default. O(keys). */
void ta_keys_default(const ta_key_rows *rows, void *cfg);

/** Nonzero if a and b hold the same value(s) of key k. O(1). */
int ta_key_num_same(const ta_key_num *k, const void *a, const void *b);

/** The index (into rows) of the first key out of its range in cfg, or -1 if every one is
 * within. O(keys). */
int ta_keys_first_bad(const ta_key_rows *rows, const void *cfg);

/** The rules between keys, once each is in range: 0 if they hold, else which one is broken
 * (1..; key_text.c words each as ta_config_problem, ta_bus_config_problem and
 * ta_tx_config_problem do). O(1). */
int ta_config_rule(const ta_config *c);
int ta_bus_config_rule(const ta_bus_config *c);
int ta_tx_config_rule(const ta_tx_config *c);

/** Nonzero if every value is within its range and the rules hold: what ta_init, ta_bus_init
 * and ta_tx_init accept (the *_problem functions are NULL exactly then). O(keys). */
int ta_config_valid(const ta_config *c);
int ta_bus_config_valid(const ta_bus_config *c);
int ta_tx_config_valid(const ta_tx_config *c);

#endif
