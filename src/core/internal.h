/* Functions shared between the core's files; not part of the public API. */
#ifndef TWINALIGN_INTERNAL_H
#define TWINALIGN_INTERNAL_H

#include "rotation.h"
#include "twinalign/twinalign.h"

/** Nonzero if v is neither NaN nor infinite (no isfinite(): freestanding builds). */
int ta_finite(ta_real v);

/** Nonzero if every configuration value is within its documented range (ta_config_problem). */
int ta_config_valid(const ta_config *c);

/** Every key of group (ta_key_group) in cfg to its default (keys.c). */
void ta_keys_default(int group, void *cfg);

/** Initial covariance, process noise, variance bounds and measurement noise from f->cfg. */
void ta_set_noise(ta_filter *f);

/** As ta_set_noise, leaving the covariance as it is. */
void ta_noise_model(ta_filter *f);

/** The misalignment estimate C_b2^b1 = exp([mu x]) C_hat. */
void ta_estimate_dcm(const ta_filter *f, ta_mat3 *c);

/** C_b^n of an INS sample (conventions: Rz(-heading) Rx(pitch) Ry(roll)). */
void ta_attitude_dcm(const ta_ins_sample *s, ta_mat3 *c);

/** Recompute the fields derived from the state once per fusion (e_phi, c_est). */
void ta_refresh_derived(ta_filter *f);

/** CRC-32 (zlib's polynomial, reflected, init and final xor 0xFFFFFFFF) of n bytes. */
uint32_t ta_crc32(const uint8_t *p, size_t n);

#endif
