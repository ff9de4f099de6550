/* The key table's walks that the other rooms use (keys.c; twinalign/keys.h is the public side). */
#ifndef TWINALIGN_SETTINGS_H
#define TWINALIGN_SETTINGS_H

#include "twinalign/keys.h"

/** Every key of group (ta_key_group) in cfg to its default. O(keys). */
void ta_keys_default(int group, void *cfg);

/** Nonzero if every configuration value is within its documented range and the rules between
 * keys hold (ta_config_problem is NULL). O(keys). */
int ta_config_valid(const ta_config *c);

#endif
