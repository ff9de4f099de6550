/*
 * A firmware that keeps every public function of libtwinalign.a: linked with --gc-sections,
 * its map file tells how much of the library a firmware really carries (the library also
 * holds the generated codec's per-signal double helpers, which nothing in the core calls).
 * ecu/check_lib.py reads the map and fails if a public function is missing here.
 */
#include "twinalign/bus.h"
#include "twinalign/guide.h"
#include "twinalign/keys.h"
#include "twinalign/pair.h"
#include "twinalign/transfer.h"
#include "twinalign/twinalign.h"

typedef void (*ta_any_fn)(void);

/* void (*)(void) is the one function pointer type every other may be cast to and back */
volatile ta_any_fn ta_size_probe_keep[] = {
    (ta_any_fn)ta_config_default, (ta_any_fn)ta_init,         (ta_any_fn)ta_step,
    (ta_any_fn)ta_get_estimate,   (ta_any_fn)ta_compensate,   (ta_any_fn)ta_blob_size,
    (ta_any_fn)ta_get_changes,    (ta_any_fn)ta_retest_mounting,
    (ta_any_fn)ta_save,           (ta_any_fn)ta_restore,      (ta_any_fn)ta_sample_interpolate,
    (ta_any_fn)ta_status_str,     (ta_any_fn)ta_bus_config_default, (ta_any_fn)ta_bus_init,
    (ta_any_fn)ta_bus_set_hook,   (ta_any_fn)ta_bus_on_frame, (ta_any_fn)ta_bus_poll,
    (ta_any_fn)ta_bus_report,     (ta_any_fn)ta_bus_alive,    (ta_any_fn)ta_rebase,
    (ta_any_fn)ta_bus_rx_ids,     (ta_any_fn)ta_bus_attach_transfer,
    (ta_any_fn)ta_bus_attach_vendor, (ta_any_fn)ta_bus_attach_profiles,
    (ta_any_fn)ta_initialised,    (ta_any_fn)ta_rebase_pending, (ta_any_fn)ta_filter_config,
    (ta_any_fn)ta_keys,           (ta_any_fn)ta_key_find,     (ta_any_fn)ta_key_field,
    (ta_any_fn)ta_key_field_const, (ta_any_fn)ta_key_value_size, (ta_any_fn)ta_key_in_range,
    (ta_any_fn)ta_keys_equal,     (ta_any_fn)ta_config_problem, (ta_any_fn)ta_bus_config_problem,
    (ta_any_fn)ta_pair_init,      (ta_any_fn)ta_pair_reset,   (ta_any_fn)ta_pair_push,
    (ta_any_fn)ta_pair_next,      (ta_any_fn)ta_pair_waiting, (ta_any_fn)ta_pair_waiting_t,
    (ta_any_fn)ta_pair_flush,     (ta_any_fn)ta_pair_counts,  (ta_any_fn)ta_pair_set_shift,
    (ta_any_fn)ta_pair_shift,     (ta_any_fn)ta_pair_coarse_enable, (ta_any_fn)ta_pair_coarse_state,
    (ta_any_fn)ta_pair_coarse_offset, (ta_any_fn)ta_pair_time_config, (ta_any_fn)ta_time_shift,
    (ta_any_fn)ta_tx_config_default, (ta_any_fn)ta_tx_config_problem, (ta_any_fn)ta_tx_init,
    (ta_any_fn)ta_tx_imu,         (ta_any_fn)ta_tx_master,    (ta_any_fn)ta_tx_estimate,
    (ta_any_fn)ta_tx_biases,      (ta_any_fn)ta_tx_attitude,  (ta_any_fn)ta_tx_blob_size,
    (ta_any_fn)ta_tx_save,        (ta_any_fn)ta_tx_restore,   (ta_any_fn)ta_tx_config_equal,
    (ta_any_fn)ta_tx_config_grade, (ta_any_fn)ta_tx_time_shift, (ta_any_fn)ta_tx_get_changes,
    (ta_any_fn)ta_tx_config_axes, (ta_any_fn)ta_tx_orientation,
    (ta_any_fn)ta_guide_config_default, (ta_any_fn)ta_guide_init, (ta_any_fn)ta_guide_step,
    (ta_any_fn)ta_guide_get,      (ta_any_fn)ta_manoeuvre_name, (ta_any_fn)ta_bus_attach_guide,
};

int main(void)
{
    return ta_size_probe_keep[0] != 0 ? 0 : 1;
}
