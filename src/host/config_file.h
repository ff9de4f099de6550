/* Configuration as text: "key = value" lines and --key value flags (host side). */
#ifndef TWINALIGN_CONFIG_FILE_H
#define TWINALIGN_CONFIG_FILE_H

#include <stddef.h>

#include "twinalign/bus.h"
#include "twinalign/twinalign.h"

/**
 * Set one key of cfg from text. Keys are the ta_config field names (model = dcm|paper);
 * a per-INS key (gyro_bias_dph, ...) sets both INSs, or one with the prefix ins1. / ins2.
 * Returns 0, or -1 with err holding "key: reason".
 */
int ta_config_set(ta_config *cfg, const char *key, const char *value, char *err, size_t errlen);

/**
 * Set one key of the bus configuration (the key without its "bus." prefix): ins1_base,
 * ins2_base, out_base (integers, 0x... allowed), extended (0|1), epoch_timeout_ms,
 * stream_timeout_ms, pos_max_age_ms, pair_max_span_ms, out_rate_hz, status_rate_hz (0 = none).
 * The whole configuration is checked as ta_bus_init would. Returns 0, or -1 with err.
 */
int ta_bus_config_set(ta_bus_config *cfg, const char *key, const char *value, char *err,
                      size_t errlen);

/** Everything a host program configures: the filter and the bus layer. */
typedef struct {
    ta_config filter;
    ta_bus_config bus;
} ta_settings;

/** Defaults of both (ta_config_default, ta_bus_config_default). */
void ta_settings_default(ta_settings *s);

/** One key: "bus.*" keys go to the bus configuration, the others to the filter's. */
int ta_settings_set(ta_settings *s, const char *key, const char *value, char *err, size_t errlen);

/** Keys a program adds on top (the daemon's); return 0 if taken, 1 if not its key, -1 on a
 * bad value with err set. */
typedef int (*ta_settings_extra)(void *user, const char *key, const char *value, char *err,
                                 size_t errlen);

/**
 * Read a config file into s (which keeps its values for keys the file leaves out); keys
 * neither the filter's nor the bus's go to extra (may be NULL). '#' starts a comment; blank
 * lines are ignored. Returns 0, or -1 with err holding "path:line: key: reason".
 */
int ta_settings_load(ta_settings *s, const char *path, ta_settings_extra extra, void *user,
                     char *err, size_t errlen);

/** Print every key with its current value, as a config file would hold it. */
void ta_settings_print(const ta_settings *s, void *stdio_file);

/** Nonzero if a and b hold the same value for every key. */
int ta_config_equal(const ta_config *a, const ta_config *b);

/** Nonzero if key names a configuration key (with or without an ins1./ins2. prefix). */
int ta_config_has_key(const char *key);

#endif
