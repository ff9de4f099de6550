/*
 * Configuration as text (host side): "key = value" lines and --key value flags, for every key
 * of the core's table (twinalign/keys.h). Keys are checked one at a time for their own range
 * when set, and the whole configuration for the rules between keys once all are in
 * (ta_settings_check), so that keys may come in any order: whatever ta_settings_print writes,
 * ta_settings_load reads back.
 */
#ifndef TWINALIGN_CONFIG_FILE_H
#define TWINALIGN_CONFIG_FILE_H

#include <stddef.h>

#include "twinalign/bus.h"
#include "twinalign/guide.h"
#include "twinalign/keys.h"
#include "twinalign/transfer.h"
#include "twinalign/twinalign.h"

/** Everything a host program configures: the filter, the bus layer and the transfer filter. */
typedef struct {
    ta_config filter;
    ta_bus_config bus;
    ta_tx_config tx;
    ta_guide_config guide; /* the guide's manoeuvres (defaults: a car) */
    int tx_grade;          /* tx.slave_grade as set (a ta_tx_grade), -1: none */
    unsigned tx_explicit;  /* which of the grade's six keys were set on their own (they win) */
} ta_settings;

/** The guide's keys (guide.*, guide_keys.c): known, set one from text (0, or -1 with err),
 * the rule between them (NULL, or what is wrong), printed as key = value lines. */
int ta_guide_key_known(const char *key);
int ta_guide_key_set(ta_guide_config *g, const char *key, const char *value, char *err,
                     size_t errlen);
const char *ta_guide_config_problem(const ta_guide_config *g);
void ta_guide_keys_print(const ta_guide_config *g, void *stdio_file);

/** Defaults of all three (ta_config_default, ta_bus_config_default, ta_tx_config_default). */
void ta_settings_default(ta_settings *s);

/**
 * Set one key from text: a filter key ("rate_hz"; a per-INS key alone sets both INSs, or one
 * with the prefix ins1. / ins2.) or a bus key ("bus.out_rate_hz"). tx.slave_grade (consumer,
 * industrial, tactical, navigation: ta_tx_config_grade) sets the slave's six bias and noise keys
 * but those set on their own, before or after it: the order of keys never matters. The value must parse as the
 * key's kind and lie in the key's range; the rules between keys are left to
 * ta_settings_check. Returns 0, or -1 with err holding "key: reason" (s unchanged).
 */
int ta_settings_set(ta_settings *s, const char *key, const char *value, char *err, size_t errlen);

/** The slave grade set (tx.slave_grade), or NULL. */
const char *ta_settings_grade_name(const ta_settings *s);

/** The whole configuration, the rules between keys included (ta_config_problem,
 * ta_bus_config_problem). Returns 0, or -1 with err holding the problem. */
int ta_settings_check(const ta_settings *s, char *err, size_t errlen);

/** Keys a program adds on top (the daemon's); return 0 if taken, 1 if not its key, -1 on a
 * bad value with err set. */
typedef int (*ta_settings_extra)(void *user, const char *key, const char *value, char *err,
                                 size_t errlen);

/**
 * Read a config file into s (which keeps its values for keys the file leaves out); keys not in
 * the table go to extra (may be NULL). '#' starts a comment; blank lines are ignored; a line
 * longer than TA_CONFIG_LINE_MAX characters is an error. The rules between keys are not
 * checked here (ta_settings_check, once every source is in). Returns 0, or -1 with err
 * holding "path:line: key: reason".
 */
#define TA_CONFIG_LINE_MAX 1024
int ta_settings_load(ta_settings *s, const char *path, ta_settings_extra extra, void *user,
                     char *err, size_t errlen);

/** As ta_settings_load on an open stream (a FILE *, closed here); path names it in errors. */
int ta_settings_load_stream(ta_settings *s, void *stdio_file, const char *path,
                            ta_settings_extra extra, void *user, char *err, size_t errlen);

/** Print every key with its current value, as a config file would hold it. */
void ta_settings_print(const ta_settings *s, void *stdio_file);

/** Nonzero if a and b hold the same value for every filter key. */
int ta_config_equal(const ta_config *a, const ta_config *b);

/** Nonzero if key names a configuration key of the table (filter or bus). */
int ta_config_has_key(const char *key);

#endif
