/* Configuration as text: "key = value" lines and --key value flags (host side). */
#ifndef TWINALIGN_CONFIG_FILE_H
#define TWINALIGN_CONFIG_FILE_H

#include <stddef.h>

#include "twinalign/twinalign.h"

/**
 * Set one key of cfg from text. Keys are the ta_config field names (model = dcm|paper);
 * a per-INS key (gyro_bias_dph, ...) sets both INSs, or one with the prefix ins1. / ins2.
 * Returns 0, or -1 with err holding "key: reason".
 */
int ta_config_set(ta_config *cfg, const char *key, const char *value, char *err, size_t errlen);

/**
 * Read a config file into cfg (which keeps its values for keys the file leaves out).
 * '#' starts a comment; blank lines are ignored. Returns 0, or -1 with err holding
 * "path:line: key: reason".
 */
int ta_config_load(ta_config *cfg, const char *path, char *err, size_t errlen);

/** Print every key with its current value, as a config file would hold it. */
void ta_config_print(const ta_config *cfg, void *stdio_file);

/** Nonzero if key names a configuration key (with or without an ins1./ins2. prefix). */
int ta_config_has_key(const char *key);

#endif
