/* The configuration keys (twinalign/keys.h): the one table, and what walks it. */

#include "math/numeric.h"
#include "settings/settings.h"
#include "twinalign/keys.h"
#include "twinalign/transfer.h"
#include "vendor/vendor.h"

#define F(field) ((uint16_t)offsetof(ta_config, field))
#define B(field) ((uint16_t)offsetof(ta_bus_config, field))
#define X(field) ((uint16_t)offsetof(ta_tx_config, field))

/* An ECU build (TA_KEYS_NO_HELP) keeps the names and drops the help lines from its flash. */
#if defined(TA_KEYS_NO_HELP) && TA_KEYS_NO_HELP
#define HELP(s) ""
#else
#define HELP(s) s
#endif

/* name, group, kind, per_ins, blob, offset, unit, def, lo, hi, idef, ilo, ihi, names, help */
#define REAL(name, per, blob, unit, def, lo, hi, help) \
    {#name, TA_KEYS_FILTER, TA_KEY_REAL, per, blob, F(name), unit, TA_R(def), TA_R(lo), TA_R(hi), \
     0, 0, 0, NULL, HELP(help)}
#define TXKEY(name, field, unit, def, lo, hi, help) \
    {"tx." name, TA_KEYS_TRANSFER, TA_KEY_REAL, 0, 0, X(field), unit, TA_R(def), TA_R(lo), \
     TA_R(hi), 0, 0, 0, NULL, HELP(help)}
#define BUSKEY(name, kind, field, unit, idef, ilo, ihi, help) \
    {"bus." name, TA_KEYS_BUS, kind, 0, 0, field, unit, 0, 0, 0, idef, ilo, ihi, NULL, HELP(help)}

static const ta_key KEYS[] = {
    {"model", TA_KEYS_FILTER, TA_KEY_ENUM, 0, 18, F(model), "", 0, 0, 0, TA_MODEL_DCM,
     TA_MODEL_DCM, TA_MODEL_PAPER, "dcm|paper", HELP("attitude measurement model: dcm or paper")},
    {"fuse_every", TA_KEYS_FILTER, TA_KEY_UINT, 0, 19, F(fuse_every), "epochs", 0, 0, 0, 8, 1,
     16, NULL, HELP("fuse the measurements averaged over this many epochs")},
    REAL(rate_hz, 0, 1, "Hz", 200, 1, 10000, "nominal epoch rate [Hz]"),
    REAL(max_gap_s, 0, 2, "s", 0.1, 1e-4, 60, "longer steps are gaps [s]"),
    REAL(gyro_bias_dph, 1, 3, "deg/h", 0.01, 0, 10, "gyro constant drift, 1 sigma [deg/h]"),
    REAL(gyro_arw_dpsh, 1, 4, "deg/sqrt(h)", 0.001, 0, 100, "gyro angle random walk [deg/sqrt(h)]"),
    REAL(gyro_bias_rw_dph_sqrth, 0, 5, "deg/h/sqrt(h)", 0.001, 0, 1000,
         "relative drift random walk [deg/h/sqrt(h)]"),
    REAL(accel_bias_ug, 1, 6, "ug", 50, 0, 1e4, "accelerometer constant bias, 1 sigma [ug]"),
    REAL(accel_vrw_ugpshz, 1, 7, "ug/sqrt(Hz)", 0.2, 0, 1e5,
         "accelerometer velocity random walk [ug/sqrt(Hz)]"),
    REAL(accel_bias_rw_ug_sqrts, 0, 8, "ug/sqrt(s)", 0.01, 0, 1e4,
         "relative bias random walk [ug/sqrt(s)]"),
    REAL(vel_noise_mps, 0, 9, "m/s", 1e-3, 1e-6, 10, "velocity-difference noise [m/s]"),
    REAL(att_noise_arcsec, 0, 10, "arcsec", 1, 1e-3, 3600, "attitude-difference noise [arcsec]"),
    REAL(init_vel_sigma_mps, 0, 11, "m/s", 0.1, 1e-4, 100,
         "initial velocity-difference sigma [m/s]"),
    REAL(init_att_sigma_arcsec, 0, 12, "arcsec", 600, 1e-2, 36000,
         "initial platform-angle sigma [arcsec]"),
    REAL(init_mis_sigma_deg, 0, 13, "deg", 1, 1e-4, 30, "initial misalignment sigma [deg]"),
    REAL(converged_sigma_arcsec, 0, 14, "arcsec", 2, 1e-3, 3600,
         "converged below this sigma [arcsec]"),
    REAL(gate_sigma, 0, 15, "sigma", 6, 0, 1000, "innovation gate [sigmas], 0 = off"),
    REAL(reset_after_s, 0, 16, "s", 1, 1e-2, 3600,
         "re-open INS error states after this long gated [s]"),
    REAL(max_speed_mps, 0, 17, "m/s", 300, 1, 3000,
         "input validation: largest velocity component [m/s]"),
    REAL(time_offset_ms, 0, 20, "ms", 0, -500, 500,
         "INS2's time offset, prior mean [ms]: its record tagged t is of time t - offset"),
    REAL(time_offset_sigma_ms, 0, 21, "ms", 20, 0, 500,
         "time offset prior 1-sigma [ms], 0 = known (held at time_offset_ms)"),
    {"lever_x_m", TA_KEYS_FILTER, TA_KEY_REAL, 0, 22, F(lever_m[0]), "m", 0, -100, 100, 0, 0, 0,
     NULL, HELP("lever arm, INS2's position from INS1 in b1: right [m]")},
    {"lever_y_m", TA_KEYS_FILTER, TA_KEY_REAL, 0, 23, F(lever_m[1]), "m", 0, -100, 100, 0, 0, 0,
     NULL, HELP("lever arm: forward [m]")},
    {"lever_z_m", TA_KEYS_FILTER, TA_KEY_REAL, 0, 24, F(lever_m[2]), "m", 0, -100, 100, 0, 0, 0,
     NULL, HELP("lever arm: up [m]")},
    REAL(lever_sigma_m, 0, 25, "m", 5, 0, 100,
         "lever arm prior 1-sigma per axis [m], 0 = known (held at lever_*_m)"),
    REAL(converged_time_offset_ms, 0, 26, "ms", 0.5, 1e-4, 500,
         "time offset converged below this sigma [ms]"),
    REAL(converged_lever_m, 0, 27, "m", 0.05, 1e-5, 100, "lever arm converged below this sigma [m]"),
    REAL(unaligned_after_s, 0, 28, "s", 120, 1, 1e6,
         "time offset not converged this long: streams flagged unaligned [s]"),
    REAL(att_lsb_arcsec, 1, 29, "arcsec", 0, 0, 3600,
         "attitude output resolution [arcsec], 0 = not quantised (on CAN: the profile's)"),
    REAL(vel_lsb_mps, 1, 30, "m/s", 0, 0, 1,
         "velocity output resolution [m/s], 0 = not quantised (on CAN: the profile's)"),
    BUSKEY("ins1_base", TA_KEY_ID, B(ins_base[0]), "", 0x100u, 0, 0x1FFFFFFFu,
           "first ID of INS1's six messages"),
    BUSKEY("ins2_base", TA_KEY_ID, B(ins_base[1]), "", 0x110u, 0, 0x1FFFFFFFu,
           "first ID of INS2's six messages"),
    {"bus.ins1_profile", TA_KEYS_BUS, TA_KEY_ENUM, 0, 0, B(profile[0]), "", 0, 0, 0,
     TA_PROFILE_TWINALIGN, TA_PROFILE_TWINALIGN, TA_PROFILE_OXTS, "twinalign|sbg|xsens|oxts",
     HELP("what INS1 speaks: twinalign (dbc/twinalign.dbc) or a vendor's (dbc/vendor/)")},
    {"bus.ins2_profile", TA_KEYS_BUS, TA_KEY_ENUM, 0, 0, B(profile[1]), "", 0, 0, 0,
     TA_PROFILE_TWINALIGN, TA_PROFILE_TWINALIGN, TA_PROFILE_IMU, "twinalign|sbg|xsens|oxts|imu",
     HELP("what INS2 speaks (imu: a raw IMU, transfer alignment, tx.* keys)")},
    BUSKEY("ins1_id_offset", TA_KEY_ID, B(id_offset[0]), "", 0, 0, 0x1FFFFFFFu,
           "added to every ID of INS1's profile"),
    BUSKEY("ins2_id_offset", TA_KEY_ID, B(id_offset[1]), "", 0, 0, 0x1FFFFFFFu,
           "added to every ID of INS2's profile"),
    {"bus.ins1_clock", TA_KEYS_BUS, TA_KEY_ENUM, 0, 0, B(clock[0]), "", 0, 0, 0, TA_CLOCK_OWN,
     TA_CLOCK_OWN, TA_CLOCK_RECEIVE, "own|receive",
     HELP("INS1's epochs on its own time (the profile's, bus.h) or the receive time")},
    {"bus.ins2_clock", TA_KEYS_BUS, TA_KEY_ENUM, 0, 0, B(clock[1]), "", 0, 0, 0, TA_CLOCK_OWN,
     TA_CLOCK_OWN, TA_CLOCK_RECEIVE, "own|receive", HELP("INS2's epochs: own or receive time")},
    BUSKEY("status_max_age_ms", TA_KEY_MS, B(status_max_age_us), "ms", 2000000u, 1, 1000000000u,
           "a vendor's solution status is trusted this long [ms]"),
    BUSKEY("out_base", TA_KEY_ID, B(out_base), "", 0x180u, 0, 0x1FFFFFFFu,
           "first ID of the nine output messages"),
    BUSKEY("extended", TA_KEY_FLAG, B(extended), "", 0, 0, 1, "1: 29-bit IDs, 0: 11-bit"),
    BUSKEY("epoch_timeout_ms", TA_KEY_MS, B(epoch_timeout_us), "ms", 20000u, 1, 1000000000u,
           "incomplete epochs dropped after [ms]"),
    BUSKEY("stream_timeout_ms", TA_KEY_MS, B(stream_timeout_us), "ms", 50000u, 1, 1000000000u,
           "a stream silent this long (or 3 of its epoch periods) is not alive [ms]"),
    BUSKEY("pos_max_age_ms", TA_KEY_MS, B(pos_max_age_us), "ms", 1000000u, 1, 1000000000u,
           "position advanced by velocity at most this long [ms]"),
    BUSKEY("pair_max_span_ms", TA_KEY_MS, B(pair_max_span_us), "ms", 20000u, 1, 1000000000u,
           "INS2 interpolated over at most this [ms]"),
    BUSKEY("out_rate_hz", TA_KEY_HZ, B(out_period_us), "Hz", 100000u, 1, 4000000000u,
           "estimate output rate [Hz], 0 = none"),
    BUSKEY("status_rate_hz", TA_KEY_HZ, B(status_period_us), "Hz", 1000000u, 1, 4000000000u,
           "status output rate [Hz], 0 = none"),
    TXKEY("imu_rate_hz", imu_rate_hz, "Hz", 100, 50, 1000, "transfer mode: the IMU's nominal rate [Hz]"),
    TXKEY("gyro_bias_dph", gyro_bias_dph, "deg/h", 1000, 1e-3, 1e5,
          "slave gyro bias prior, 1 sigma [deg/h]"),
    TXKEY("accel_bias_mg", accel_bias_mg, "mg", 10, 1e-4, 1000,
          "slave accelerometer bias prior, 1 sigma [mg]"),
    TXKEY("master_gyro_bias_dph", master_gyro_bias_dph, "deg/h", 0.01, 0, 1e4,
          "INS1's own gyro bias, 1 sigma [deg/h]: the slave's is known relative to it"),
    TXKEY("master_accel_bias_ug", master_accel_bias_ug, "ug", 50, 0, 1e5,
          "INS1's own accelerometer bias, 1 sigma [ug]: the slave's is known relative to it"),
    TXKEY("gyro_arw_dpsh", gyro_arw_dpsh, "deg/sqrt(h)", 0.3, 1e-5, 100,
          "slave gyro angle random walk [deg/sqrt(h)]"),
    TXKEY("accel_vrw_ugpshz", accel_vrw_ugpshz, "ug/sqrt(Hz)", 100, 1e-3, 1e5,
          "slave accelerometer velocity random walk [ug/sqrt(Hz)]"),
    TXKEY("gyro_bias_rw_dph_sqrth", gyro_bias_rw_dph_sqrth, "deg/h/sqrt(h)", 20, 0, 1e5,
          "slave gyro bias random walk [deg/h/sqrt(h)]"),
    TXKEY("accel_bias_rw_ug_sqrts", accel_bias_rw_ug_sqrts, "ug/sqrt(s)", 20, 0, 1e5,
          "slave accelerometer bias random walk [ug/sqrt(s)]"),
    TXKEY("vel_noise_mps", vel_noise_mps, "m/s", 0.005, 1e-5, 10, "INS1 velocity noise [m/s]"),
    TXKEY("att_noise_arcsec", att_noise_arcsec, "arcsec", 5, 1e-2, 36000,
          "INS1 attitude noise [arcsec]"),
    TXKEY("init_att_sigma_deg", init_att_sigma_deg, "deg", 1, 1e-4, 30,
          "slave attitude sigma at its start, beyond the misalignment's [deg]"),
    TXKEY("init_vel_sigma_mps", init_vel_sigma_mps, "m/s", 0.5, 1e-4, 100,
          "slave velocity sigma at its start [m/s]"),
    TXKEY("init_mis_sigma_deg", init_mis_sigma_deg, "deg", 3, 1e-4, 30,
          "misalignment prior 1-sigma [deg]"),
    TXKEY("time_offset_ms", time_offset_ms, "ms", 0, -200, 200,
          "the IMU's time offset, prior mean [ms]: its sample tagged t is of time t - offset"),
    TXKEY("time_offset_sigma_ms", time_offset_sigma_ms, "ms", 30, 0, 200,
          "time offset prior 1-sigma [ms], 0 = held"),
    TXKEY("lever_x_m", lever_m[0], "m", 0, -100, 100, "lever arm, the IMU from INS1 in b1: right [m]"),
    TXKEY("lever_y_m", lever_m[1], "m", 0, -100, 100, "lever arm: forward [m]"),
    TXKEY("lever_z_m", lever_m[2], "m", 0, -100, 100, "lever arm: up [m]"),
    TXKEY("lever_sigma_m", lever_sigma_m, "m", 1, 0, 100,
          "lever arm prior 1-sigma per axis [m], 0 = held"),
    TXKEY("converged_sigma_arcsec", converged_sigma_arcsec, "arcsec", 30, 1e-2, 36000,
          "misalignment converged below this sigma [arcsec]"),
    TXKEY("converged_time_offset_ms", converged_time_offset_ms, "ms", 1, 1e-4, 200,
          "time offset converged below this sigma [ms]"),
    TXKEY("converged_lever_m", converged_lever_m, "m", 0.05, 1e-5, 100,
          "lever arm converged below this sigma [m]"),
    TXKEY("gate_sigma", gate_sigma, "sigma", 6, 0, 1000, "innovation gate [sigmas], 0 = off"),
    TXKEY("max_gap_s", max_gap_s, "s", 0.1, 1e-3, 10, "a longer IMU step restarts the slave [s]"),
    TXKEY("max_speed_mps", max_speed_mps, "m/s", 300, 1, 3000,
          "input validation: largest velocity component [m/s]"),
};
#undef HELP
#undef REAL
#undef TXKEY
#undef X
#undef BUSKEY
#undef F
#undef B

#define NKEYS (sizeof KEYS / sizeof KEYS[0])

const ta_key *ta_keys(size_t *n)
{
    if (n != NULL) {
        *n = NKEYS;
    }
    return KEYS;
}

/* No strcmp: an ECU's library may use nothing of libc but memset and memcpy. */
static int same(const char *a, const char *b)
{
    while (*a != '\0' && *a == *b) {
        ++a;
        ++b;
    }
    return *a == *b;
}

const ta_key *ta_key_find(const char *name, int *ins)
{
    size_t i;
    int which = -1;
    if (name == NULL) {
        return NULL;
    }
    if (name[0] == 'i' && name[1] == 'n' && name[2] == 's' && (name[3] == '1' || name[3] == '2') &&
        name[4] == '.') {
        which = name[3] - '1';
        name += 5;
    }
    if (ins != NULL) {
        *ins = which;
    }
    for (i = 0; i < NKEYS; ++i) {
        if (same(KEYS[i].name, name)) {
            return which >= 0 && !KEYS[i].per_ins ? NULL : &KEYS[i];
        }
    }
    return NULL;
}

size_t ta_key_value_size(const ta_key *k)
{
    if (k == NULL) {
        return 0;
    }
    switch (k->kind) {
    case TA_KEY_REAL: return sizeof(ta_real);
    case TA_KEY_ENUM: /* an int, like a flag */
    case TA_KEY_FLAG: return sizeof(int);
    default: return sizeof(uint32_t);
    }
}

const void *ta_key_field_const(const ta_key *k, const void *cfg, int ins)
{
    if (k == NULL || cfg == NULL) {
        return NULL;
    }
    return (const char *)cfg + k->offset + (k->per_ins && ins > 0 ? ta_key_value_size(k) : 0u);
}

void *ta_key_field(const ta_key *k, void *cfg, int ins)
{
    if (k == NULL || cfg == NULL) {
        return NULL;
    }
    return (char *)cfg + k->offset + (k->per_ins && ins > 0 ? ta_key_value_size(k) : 0u);
}

/* The value of an integer-like key as uint32_t (negative enums and flags read as huge). */
static uint32_t get_u32(const ta_key *k, const void *p)
{
    switch (k->kind) {
    case TA_KEY_ENUM: /* a negative value becomes out of range */
    case TA_KEY_FLAG: {
        const int v = *(const int *)p;
        return v < 0 ? 0xFFFFFFFFu : (uint32_t)v;
    }
    default: return *(const uint32_t *)p;
    }
}

int ta_key_in_range(const ta_key *k, const void *cfg, int ins)
{
    const void *p = ta_key_field_const(k, cfg, ins);
    if (p == NULL) {
        return 0;
    }
    if (k->kind == TA_KEY_REAL) {
        const ta_real v = *(const ta_real *)p;
        return ta_finite(v) && v >= k->lo && v <= k->hi;
    } else {
        const uint32_t v = get_u32(k, p);
        return (k->kind == TA_KEY_HZ && v == 0) || (v >= k->ilo && v <= k->ihi);
    }
}

/* Every key of one group to its default. */
void ta_keys_default(int group, void *cfg)
{
    size_t i;
    int ins;
    for (i = 0; i < NKEYS; ++i) {
        const ta_key *k = &KEYS[i];
        if (k->group != group) {
            continue;
        }
        for (ins = 0; ins <= (k->per_ins ? 1 : 0); ++ins) {
            void *p = ta_key_field(k, cfg, ins);
            switch (k->kind) {
            case TA_KEY_REAL: *(ta_real *)p = k->def; break;
            case TA_KEY_ENUM:
            case TA_KEY_FLAG: *(int *)p = (int)k->idef; break;
            default: *(uint32_t *)p = k->idef; break;
            }
        }
    }
}

int ta_keys_equal(int group, const void *a, const void *b)
{
    size_t i;
    int ins;
    if (a == NULL || b == NULL) {
        return 0;
    }
    for (i = 0; i < NKEYS; ++i) {
        const ta_key *k = &KEYS[i];
        if (k->group != group) {
            continue;
        }
        for (ins = 0; ins <= (k->per_ins ? 1 : 0); ++ins) {
            const void *x = ta_key_field_const(k, a, ins), *y = ta_key_field_const(k, b, ins);
            if (k->kind == TA_KEY_REAL ? *(const ta_real *)x != *(const ta_real *)y
                                       : get_u32(k, x) != get_u32(k, y)) {
                return 0;
            }
        }
    }
    return 1;
}

static const char *first_out_of_range(int group, const void *cfg)
{
    size_t i;
    int ins;
    for (i = 0; i < NKEYS; ++i) {
        if (KEYS[i].group != group) {
            continue;
        }
        for (ins = 0; ins <= (KEYS[i].per_ins ? 1 : 0); ++ins) {
            if (!ta_key_in_range(&KEYS[i], cfg, ins)) {
                return KEYS[i].name;
            }
        }
    }
    return NULL;
}

const char *ta_config_problem(const ta_config *c)
{
    const char *bad;
    if (c == NULL) {
        return "no configuration";
    }
    if ((bad = first_out_of_range(TA_KEYS_FILTER, c)) != NULL) {
        return bad;
    }
    if (c->max_gap_s * c->rate_hz < 1) {
        return "max_gap_s, rate_hz: max_gap_s is shorter than one epoch (1 / rate_hz)";
    }
    return NULL;
}

const char *ta_tx_config_problem(const ta_tx_config *c)
{
    const char *bad;
    if (c == NULL) {
        return "no configuration";
    }
    if ((bad = first_out_of_range(TA_KEYS_TRANSFER, c)) != NULL) {
        return bad;
    }
    if (c->max_gap_s * c->imu_rate_hz < TA_R(1.5)) {
        return "tx.max_gap_s, tx.imu_rate_hz: max_gap_s is shorter than 1.5 IMU periods";
    }
    return NULL;
}

static int overlap(uint32_t a, uint32_t na, uint32_t b, uint32_t nb)
{
    return a < b + nb && b < a + na;
}

const char *ta_bus_config_problem(const ta_bus_config *c)
{
    static const char *const beyond[3] = {
        "bus.ins1_base, bus.ins1_id_offset, bus.extended: INS1's IDs do not fit in the ID width",
        "bus.ins2_base, bus.ins2_id_offset, bus.extended: INS2's IDs do not fit in the ID width",
        "bus.out_base, bus.extended: the nine output IDs do not fit in the ID width"};
    const char *bad;
    uint32_t limit;
    int i;
    if (c == NULL) {
        return "no configuration";
    }
    if ((bad = first_out_of_range(TA_KEYS_BUS, c)) != NULL) {
        return bad;
    }
    limit = c->extended ? (1ul << 29) : (1ul << 11);
    if (!ta_vendor_available(c->profile[0])) {
        return "bus.ins1_profile: not in this build (CMake TA_PROFILES)";
    }
    if (!ta_vendor_available(c->profile[1])) {
        return "bus.ins2_profile: not in this build (CMake TA_PROFILES)";
    }
    {
        static const char both[] = "bus.ins1_base, bus.ins2_base, bus.insN_id_offset, "
                                   "bus.insN_profile: INS1's and INS2's IDs overlap";
        static const char *const clash[3] = {
            both,
            "bus.ins1_base, bus.ins1_id_offset, bus.out_base: INS1's and the output IDs overlap",
            "bus.ins2_base, bus.ins2_id_offset, bus.out_base: INS2's and the output IDs overlap"};
        uint32_t lo[3], hi[3];
        for (i = 0; i < 2; ++i) {      /* each INS's IDs: [lo, hi] */
            ta_vendor_ids(c->profile[i], &lo[i], &hi[i]);
            if (c->profile[i] == TA_PROFILE_TWINALIGN || c->profile[i] == TA_PROFILE_IMU) {
                if (c->ins_base[i] >= limit || limit - c->ins_base[i] <= hi[i]) {
                    return beyond[i];
                }
                lo[i] += c->ins_base[i];
                hi[i] += c->ins_base[i];
            }
            if (c->id_offset[i] >= limit || limit - c->id_offset[i] <= hi[i]) {
                return beyond[i];
            }
            lo[i] += c->id_offset[i];
            hi[i] += c->id_offset[i];
        }
        if (c->out_base >= limit || limit - c->out_base < TA_BUS_OUT_MSGS) {
            return beyond[2];
        }
        lo[2] = c->out_base;
        hi[2] = c->out_base + TA_BUS_OUT_MSGS - 1;
        if (overlap(lo[0], hi[0] - lo[0] + 1, lo[1], hi[1] - lo[1] + 1)) {
            return clash[0];
        }
        for (i = 0; i < 2; ++i) {
            if (overlap(lo[i], hi[i] - lo[i] + 1, lo[2], hi[2] - lo[2] + 1)) {
                return clash[1 + i];
            }
        }
    }
    return NULL;
}
