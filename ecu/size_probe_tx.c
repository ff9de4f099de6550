/*
 * A transfer-alignment firmware (twinalign/transfer.h only: the slave IMU's strapdown inside the
 * filter, no dual-INS filter, no bus layer): its map says what of libtwinalign.a such a
 * firmware links (--gc-sections). ecu/check_lib.py --tx-map reads it.
 */
#include "twinalign/transfer.h"

typedef void (*ta_any_fn)(void);

volatile ta_any_fn ta_size_probe_keep[] = {
    (ta_any_fn)ta_tx_config_default, (ta_any_fn)ta_tx_config_problem, (ta_any_fn)ta_tx_init,
    (ta_any_fn)ta_tx_imu,         (ta_any_fn)ta_tx_master,    (ta_any_fn)ta_tx_estimate,
    (ta_any_fn)ta_tx_biases,      (ta_any_fn)ta_tx_attitude,  (ta_any_fn)ta_tx_blob_size,
    (ta_any_fn)ta_tx_save,        (ta_any_fn)ta_tx_restore,   (ta_any_fn)ta_tx_config_equal,
    (ta_any_fn)ta_tx_config_grade, (ta_any_fn)ta_tx_time_shift, (ta_any_fn)ta_tx_get_changes,
    (ta_any_fn)ta_tx_config_axes, (ta_any_fn)ta_tx_orientation,
};

int main(void)
{
    return ta_size_probe_keep[0] != 0 ? 0 : 1;
}
