/*
 * The configuration keys, one row each: the columns of twinalign/keys.h's ta_key. Included by
 * keys.c (the numbers a firmware needs: defaults, ranges, places in the state blob) and by
 * key_text.c (with the names, units and help lines, for the text a host parses and prints), so
 * that the two can never disagree. The includer defines FKEY (filter keys), BKEY (bus keys) and
 * XKEY (transfer keys), each taking
 *   (name, kind, per_ins, blob, offset, unit, def, lo, hi, idef, ilo, ihi, names, help).
 * No include guard: it is a list, included where it is expanded.
 */
#define F(field) ((uint16_t)offsetof(ta_config, field))
#define B(field) ((uint16_t)offsetof(ta_bus_config, field))
#define X(field) ((uint16_t)offsetof(ta_tx_config, field))
#define REAL(name, per, blob, unit, def, lo, hi, help) \
    FKEY(#name, TA_KEY_REAL, per, blob, F(name), unit, TA_R(def), TA_R(lo), TA_R(hi), 0, 0, 0, \
         NULL, help)
#define TXKEY(name, field, unit, def, lo, hi, help) \
    XKEY("tx." name, TA_KEY_REAL, 0, 0, X(field), unit, TA_R(def), TA_R(lo), TA_R(hi), 0, 0, 0, \
         NULL, help)
#define BUSKEY(name, kind, field, unit, idef, ilo, ihi, help) \
    BKEY("bus." name, kind, 0, 0, field, unit, 0, 0, 0, idef, ilo, ihi, NULL, help)

    FKEY("model", TA_KEY_ENUM, 0, 18, F(model), "", 0, 0, 0, TA_MODEL_DCM,
         TA_MODEL_DCM, TA_MODEL_PAPER, "dcm|paper", "attitude measurement model: dcm or paper")
    FKEY("fuse_every", TA_KEY_UINT, 0, 19, F(fuse_every), "epochs", 0, 0, 0, 8, 1,
         16, NULL, "fuse the measurements averaged over this many epochs")
    REAL(rate_hz, 0, 1, "Hz", 200, 1, 10000, "nominal epoch rate [Hz]")
    REAL(max_gap_s, 0, 2, "s", 0.1, 1e-4, 60, "longer steps are gaps [s]")
    REAL(gyro_bias_dph, 1, 3, "deg/h", 0.01, 0, 10, "gyro constant drift, 1 sigma [deg/h]")
    REAL(gyro_arw_dpsh, 1, 4, "deg/sqrt(h)", 0.001, 0, 100, "gyro angle random walk [deg/sqrt(h)]")
    REAL(gyro_bias_rw_dph_sqrth, 0, 5, "deg/h/sqrt(h)", 0.001, 0, 1000,
         "relative drift random walk [deg/h/sqrt(h)]")
    REAL(accel_bias_ug, 1, 6, "ug", 50, 0, 1e4, "accelerometer constant bias, 1 sigma [ug]")
    REAL(accel_vrw_ugpshz, 1, 7, "ug/sqrt(Hz)", 0.2, 0, 1e5,
         "accelerometer velocity random walk [ug/sqrt(Hz)]")
    REAL(accel_bias_rw_ug_sqrts, 0, 8, "ug/sqrt(s)", 0.01, 0, 1e4,
         "relative bias random walk [ug/sqrt(s)]")
    REAL(vel_noise_mps, 0, 9, "m/s", 1e-3, 1e-6, 10, "velocity-difference noise [m/s]")
    REAL(att_noise_arcsec, 0, 10, "arcsec", 1, 1e-3, 3600, "attitude-difference noise [arcsec]")
    REAL(init_vel_sigma_mps, 0, 11, "m/s", 0.1, 1e-4, 100,
         "initial velocity-difference sigma [m/s]")
    REAL(init_att_sigma_arcsec, 0, 12, "arcsec", 600, 1e-2, 36000,
         "initial platform-angle sigma [arcsec]")
    REAL(init_mis_sigma_deg, 0, 13, "deg", 1, 1e-4, 30, "initial misalignment sigma [deg]")
    REAL(converged_sigma_arcsec, 0, 14, "arcsec", 2, 1e-3, 3600,
         "converged below this sigma [arcsec]")
    REAL(gate_sigma, 0, 15, "sigma", 6, 0, 1000, "innovation gate [sigmas], 0 = off")
    REAL(reset_after_s, 0, 16, "s", 1, 1e-2, 3600,
         "re-open INS error states after this long gated [s]")
    REAL(max_speed_mps, 0, 17, "m/s", 300, 1, 3000,
         "input validation: largest velocity component [m/s]")
    REAL(time_offset_ms, 0, 20, "ms", 0, -500, 500,
         "INS2's time offset, prior mean [ms]: its record tagged t is of time t - offset")
    REAL(time_offset_sigma_ms, 0, 21, "ms", 20, 0, 500,
         "time offset prior 1-sigma [ms], 0 = known (held at time_offset_ms)")
    FKEY("lever_x_m", TA_KEY_REAL, 0, 22, F(lever_m[0]), "m", 0, -100, 100, 0, 0, 0,
         NULL, "lever arm, INS2's position from INS1 in b1: right [m]")
    FKEY("lever_y_m", TA_KEY_REAL, 0, 23, F(lever_m[1]), "m", 0, -100, 100, 0, 0, 0,
         NULL, "lever arm: forward [m]")
    FKEY("lever_z_m", TA_KEY_REAL, 0, 24, F(lever_m[2]), "m", 0, -100, 100, 0, 0, 0,
         NULL, "lever arm: up [m]")
    REAL(lever_sigma_m, 0, 25, "m", 5, 0, 100,
         "lever arm prior 1-sigma per axis [m], 0 = known (held at lever_*_m)")
    REAL(converged_time_offset_ms, 0, 26, "ms", 0.5, 1e-4, 500,
         "time offset converged below this sigma [ms]")
    REAL(converged_lever_m, 0, 27, "m", 0.05, 1e-5, 100, "lever arm converged below this sigma [m]")
    REAL(unaligned_after_s, 0, 28, "s", 120, 1, 1e6,
         "time offset not converged this long: streams flagged unaligned [s]")
    REAL(att_lsb_arcsec, 1, 29, "arcsec", 0, 0, 3600,
         "attitude output resolution [arcsec], 0 = not quantised (on CAN: the profile's)")
    REAL(vel_lsb_mps, 1, 30, "m/s", 0, 0, 1,
         "velocity output resolution [m/s], 0 = not quantised (on CAN: the profile's)")
    REAL(consistency_window_s, 0, 31, "s", 10, 1, 3600,
         "consistency monitor window: innovations tested against their chi-square band [s]")
    REAL(noise_learn_max, 0, 32, "x", 100, 1, 1e4,
         "measurement noise learnt from the data up to this many times the configured (1 = off)")
    BUSKEY("ins1_base", TA_KEY_ID, B(ins_base[0]), "", 0x100u, 0, 0x1FFFFFFFu,
         "first ID of INS1's six messages")
    BUSKEY("ins2_base", TA_KEY_ID, B(ins_base[1]), "", 0x110u, 0, 0x1FFFFFFFu,
         "first ID of INS2's six messages")
    BKEY("bus.ins1_profile", TA_KEY_ENUM, 0, 0, B(profile[0]), "", 0, 0, 0,
         TA_PROFILE_TWINALIGN, TA_PROFILE_TWINALIGN, TA_PROFILE_OXTS, "twinalign|sbg|xsens|oxts",
         "what INS1 speaks: twinalign (dbc/twinalign.dbc) or a vendor's (dbc/vendor/)")
    BKEY("bus.ins2_profile", TA_KEY_ENUM, 0, 0, B(profile[1]), "", 0, 0, 0,
         TA_PROFILE_TWINALIGN, TA_PROFILE_TWINALIGN, TA_PROFILE_IMU, "twinalign|sbg|xsens|oxts|imu",
         "what INS2 speaks (imu: a raw IMU, transfer alignment, tx.* keys)")
    BUSKEY("ins1_id_offset", TA_KEY_ID, B(id_offset[0]), "", 0, 0, 0x1FFFFFFFu,
         "added to every ID of INS1's profile")
    BUSKEY("ins2_id_offset", TA_KEY_ID, B(id_offset[1]), "", 0, 0, 0x1FFFFFFFu,
         "added to every ID of INS2's profile")
    BKEY("bus.ins1_clock", TA_KEY_ENUM, 0, 0, B(clock[0]), "", 0, 0, 0, TA_CLOCK_OWN,
         TA_CLOCK_OWN, TA_CLOCK_RECEIVE, "own|receive",
         "INS1's epochs on its own time (the profile's, bus.h) or the receive time")
    BKEY("bus.ins2_clock", TA_KEY_ENUM, 0, 0, B(clock[1]), "", 0, 0, 0, TA_CLOCK_OWN,
         TA_CLOCK_OWN, TA_CLOCK_RECEIVE, "own|receive", "INS2's epochs: own or receive time")
    BUSKEY("status_max_age_ms", TA_KEY_MS, B(status_max_age_us), "ms", 2000000u, 1, 1000000000u,
         "a vendor's solution status is trusted this long [ms]")
    BUSKEY("out_base", TA_KEY_ID, B(out_base), "", 0x180u, 0, 0x1FFFFFFFu,
         "first ID of the nine output messages")
    BUSKEY("extended", TA_KEY_FLAG, B(extended), "", 0, 0, 1, "1: 29-bit IDs, 0: 11-bit")
    BUSKEY("epoch_timeout_ms", TA_KEY_MS, B(epoch_timeout_us), "ms", 20000u, 1, 1000000000u,
         "incomplete epochs dropped after [ms]")
    BUSKEY("stream_timeout_ms", TA_KEY_MS, B(stream_timeout_us), "ms", 50000u, 1, 1000000000u,
         "a stream silent this long (or 3 of its epoch periods) is not alive [ms]")
    BUSKEY("pos_max_age_ms", TA_KEY_MS, B(pos_max_age_us), "ms", 1000000u, 1, 1000000000u,
         "position advanced by velocity at most this long [ms]")
    BUSKEY("pair_max_span_ms", TA_KEY_MS, B(pair_max_span_us), "ms", 20000u, 1, 1000000000u,
         "INS2 interpolated over at most this [ms]")
    BUSKEY("out_rate_hz", TA_KEY_HZ, B(out_period_us), "Hz", 100000u, 1, 4000000000u,
         "estimate output rate [Hz], 0 = none")
    BUSKEY("status_rate_hz", TA_KEY_HZ, B(status_period_us), "Hz", 1000000u, 1, 4000000000u,
         "status output rate [Hz], 0 = none")
    TXKEY("imu_rate_hz", imu_rate_hz, "Hz", 100, 50, 1000, "transfer mode: the IMU's nominal rate [Hz]")
    TXKEY("gyro_bias_dph", gyro_bias_dph, "deg/h", 1000, 1e-3, 1e5,
         "slave gyro bias prior, 1 sigma [deg/h]")
    TXKEY("accel_bias_mg", accel_bias_mg, "mg", 10, 1e-4, 1000,
         "slave accelerometer bias prior, 1 sigma [mg]")
    TXKEY("master_gyro_bias_dph", master_gyro_bias_dph, "deg/h", 0.01, 0, 1e4,
         "INS1's own gyro bias, 1 sigma [deg/h]: the slave's is known relative to it")
    TXKEY("master_accel_bias_ug", master_accel_bias_ug, "ug", 50, 0, 1e5,
         "INS1's own accelerometer bias, 1 sigma [ug]: the slave's is known relative to it")
    TXKEY("gyro_arw_dpsh", gyro_arw_dpsh, "deg/sqrt(h)", 0.3, 1e-5, 100,
         "slave gyro angle random walk [deg/sqrt(h)]")
    TXKEY("accel_vrw_ugpshz", accel_vrw_ugpshz, "ug/sqrt(Hz)", 100, 1e-3, 1e5,
         "slave accelerometer velocity random walk [ug/sqrt(Hz)]")
    TXKEY("gyro_bias_rw_dph_sqrth", gyro_bias_rw_dph_sqrth, "deg/h/sqrt(h)", 20, 0, 1e5,
         "slave gyro bias random walk [deg/h/sqrt(h)]")
    TXKEY("accel_bias_rw_ug_sqrts", accel_bias_rw_ug_sqrts, "ug/sqrt(s)", 20, 0, 1e5,
         "slave accelerometer bias random walk [ug/sqrt(s)]")
    TXKEY("vel_noise_mps", vel_noise_mps, "m/s", 0.005, 1e-5, 10, "INS1 velocity noise [m/s]")
    TXKEY("att_noise_arcsec", att_noise_arcsec, "arcsec", 5, 1e-2, 36000,
         "INS1 attitude noise [arcsec]")
    TXKEY("init_att_sigma_deg", init_att_sigma_deg, "deg", 1, 1e-4, 30,
         "slave attitude sigma at its start, beyond the misalignment's [deg]")
    TXKEY("init_vel_sigma_mps", init_vel_sigma_mps, "m/s", 0.5, 1e-4, 100,
         "slave velocity sigma at its start [m/s]")
    TXKEY("init_mis_sigma_deg", init_mis_sigma_deg, "deg", 3, 1e-4, 30,
         "misalignment prior 1-sigma [deg]")
    TXKEY("time_offset_ms", time_offset_ms, "ms", 0, -1000, 1000,
         "the IMU's time offset, prior mean [ms]: its sample tagged t is of time t - offset")
    TXKEY("time_offset_sigma_ms", time_offset_sigma_ms, "ms", 30, 0, 200,
         "time offset prior 1-sigma [ms], 0 = held")
    TXKEY("lever_x_m", lever_m[0], "m", 0, -100, 100, "lever arm, the IMU from INS1 in b1: right [m]")
    TXKEY("lever_y_m", lever_m[1], "m", 0, -100, 100, "lever arm: forward [m]")
    TXKEY("lever_z_m", lever_m[2], "m", 0, -100, 100, "lever arm: up [m]")
    TXKEY("lever_sigma_m", lever_sigma_m, "m", 1, 0, 100,
         "lever arm prior 1-sigma per axis [m], 0 = held")
    TXKEY("converged_sigma_arcsec", converged_sigma_arcsec, "arcsec", 30, 1e-2, 36000,
         "misalignment converged below this sigma [arcsec]")
    TXKEY("converged_time_offset_ms", converged_time_offset_ms, "ms", 1, 1e-4, 200,
         "time offset converged below this sigma [ms]")
    TXKEY("converged_lever_m", converged_lever_m, "m", 0.05, 1e-5, 100,
         "lever arm converged below this sigma [m]")
    TXKEY("gate_sigma", gate_sigma, "sigma", 6, 0, 1000, "innovation gate [sigmas], 0 = off")
    TXKEY("max_gap_s", max_gap_s, "s", 0.1, 1e-3, 10, "a longer IMU step restarts the slave [s]")
    TXKEY("max_speed_mps", max_speed_mps, "m/s", 300, 1, 3000,
         "input validation: largest velocity component [m/s]")
    TXKEY("consistency_window_s", consistency_window_s, "s", 10, 1, 3600,
         "consistency monitor window: innovations tested against their chi-square band [s]")
    TXKEY("noise_learn_max", noise_learn_max, "x", 100, 1, 1e4,
         "INS1 noise learnt from the data up to this many times the configured (1 = off)")
    TXKEY("unaligned_after_s", unaligned_after_s, "s", 60, 1, 1e6,
         "time offset not found this long: streams flagged unaligned [s]")
    TXKEY("master_heading_sigma_deg", master_heading_sigma_deg, "deg", 0, 0, 10,
         "INS1's own heading error, 1 sigma [deg], 0 = exact (an aided master's: 0.5)")
    TXKEY("master_heading_tau_s", master_heading_tau_s, "s", 60, 1, 1e5,
         "its correlation time [s]")
    TXKEY("mount_theta_deg", mount_deg[0], "deg", 0, -90, 90,
         "the slave's nominal mounting, C_b2^b1 as the estimate's Euler angles: dtheta [deg]")
    TXKEY("mount_gamma_deg", mount_deg[1], "deg", 0, -180, 180, "nominal mounting: dgamma [deg]")
    TXKEY("mount_psi_deg", mount_deg[2], "deg", 0, -180, 180, "nominal mounting: dpsi [deg]")
    XKEY("tx.orientation", TA_KEY_ENUM, 0, 0, X(orientation), "", 0, 0, 0, TA_TX_ORIENT_SEARCH,
         TA_TX_ORIENT_SEARCH, TA_TX_ORIENT_NOMINAL, "search|nominal",
         "search: the slave's orientation found from the data first; nominal: the tx.mount_* "
         "angles trusted to within tx.init_mis_sigma_deg")

#undef REAL
#undef TXKEY
#undef BUSKEY
#undef F
#undef B
#undef X
