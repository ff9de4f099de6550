/* Transfer alignment's keys (ta_tx_config): their numbers from key_rows.h, and the rule
 * between them. */
#include <stddef.h>

#include "settings/settings.h"
#include "twinalign/transfer.h"

#define TA_ROWS_TRANSFER
#include "settings/key_numbers.h"

const ta_key_rows ta_tx_keys = {ROWS, sizeof ROWS / sizeof ROWS[0]};

int ta_tx_config_rule(const ta_tx_config *c)
{
    return c->max_gap_s * c->imu_rate_hz < TA_R(1.5) ? 1 : 0;
}

int ta_tx_config_valid(const ta_tx_config *c)
{
    return c != NULL && ta_keys_first_bad(&ta_tx_keys, c) < 0 &&
           ta_tx_config_rule(c) == 0;
}
