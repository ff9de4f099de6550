/* The calibration state file (twinalignd, twinalign --state-out): the core's CRC-checked blob (ta_save), written to
 * a temporary file, fsync'ed and renamed over the old one, so that a crash at any moment
 * leaves either the old state or the new one. */
#ifndef TWINALIGN_PERSIST_H
#define TWINALIGN_PERSIST_H

#include <stddef.h>

#include "twinalign/transfer.h"
#include "twinalign/twinalign.h"

/** Save f to path. Returns 0, or -1 with err set. */
int ta_state_save(const char *path, const ta_filter *f, char *err, size_t errlen);

/**
 * Load path into f if it holds a valid state saved with the configuration cfg. Returns 1
 * (loaded), 0 (no such file) or -1 (unreadable, truncated, corrupt, foreign, another scalar
 * type or version, or other filter settings: why says which; f untouched).
 */
int ta_state_load(const char *path, const ta_config *cfg, ta_filter *f, char *why, size_t len);

/** Transfer alignment's calibration (ta_tx_save) to path, as ta_state_save. */
int ta_tx_state_save(const char *path, const ta_tx *f, char *err, size_t errlen);

/**
 * Load path into f (ta_tx_restore: the slave restarts from the next INS1 record) if it holds a
 * calibration saved with the transfer configuration cfg. Returns 1, 0 (no such file) or -1 with
 * why set (as ta_state_load; a dual-INS state file is "not a state of this build"); f untouched
 * unless 1.
 */
int ta_tx_state_load(const char *path, const ta_tx_config *cfg, ta_tx *f, char *why, size_t len);

/** Read path, a dual-INS state (ta_save: into f, returns 1) or a transfer calibration
 * (ta_tx_save: into tx, returns 2), whatever settings it was saved with; -1 with why set. */
int ta_state_read_any(const char *path, ta_filter *f, ta_tx *tx, char *why, size_t len);

#endif
