/*
 * The transfer-alignment firmware whose size ecu/check_lib.py reports (the ECU guide's table):
 * a raw IMU's samples and INS1's records in from volatile mailboxes (its drivers stand in),
 * the estimate out, the calibration kept in a flash page; no dual-INS filter, no bus layer, no
 * text. Built and linked by ecu/CMakeLists.txt with --gc-sections, never run.
 */
#include <stdint.h>

#include "twinalign/transfer.h"

volatile ta_imu_sample ta_fw_imu;      /* the IMU driver's latest sample */
volatile ta_ins_sample ta_fw_master;   /* INS1's latest record */
volatile int64_t ta_fw_master_t_us;
volatile int ta_fw_master_new;
volatile ta_real ta_fw_estimate[3];

static ta_tx tx;
static uint8_t flash_page[4096];

int main(void)
{
    ta_tx_config c;
    ta_estimate est;
    uint32_t k;
    int i;
    ta_tx_config_default(&c);
    if (ta_tx_init(&tx, &c) != TA_OK) {
        return 1;
    }
    (void)ta_tx_restore(&tx, flash_page, sizeof flash_page);
    for (k = 0;; ++k) {
        ta_imu_sample s;
        s.t_us = ta_fw_imu.t_us;
        for (i = 0; i < 3; ++i) {
            s.dang[i] = ta_fw_imu.dang[i];
            s.dvel[i] = ta_fw_imu.dvel[i];
        }
        (void)ta_tx_imu(&tx, &s);
        if (ta_fw_master_new) {
            ta_ins_sample m;
            m.heading = ta_fw_master.heading;
            m.pitch = ta_fw_master.pitch;
            m.roll = ta_fw_master.roll;
            for (i = 0; i < 3; ++i) {
                m.vel[i] = ta_fw_master.vel[i];
            }
            m.lat = ta_fw_master.lat;
            m.lon = ta_fw_master.lon;
            m.alt = ta_fw_master.alt;
            ta_fw_master_new = 0;
            (void)ta_tx_master(&tx, ta_fw_master_t_us, &m);
        }
        if ((k & 0xFFFFu) == 0 && ta_tx_blob_size() <= sizeof flash_page) {
            (void)ta_tx_estimate(&tx, &est);
            ta_fw_estimate[0] = est.angle[0];
            (void)ta_tx_save(&tx, flash_page, sizeof flash_page);
        }
    }
}
