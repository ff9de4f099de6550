/*
 * twinalign: dynamic calibration of the installation misalignment between two INSs.
 *
 * The portable core. C99, no heap, no OS calls, no global mutable state: the caller owns one
 * ta_filter and passes it to every call. Deterministic: the same inputs give the same bits.
 * Stack: bounded and small (no recursion, no VLAs). Not thread-safe per instance (one
 * instance per thread); separate instances are independent.
 *
 * Method (Hua et al., Sensors 2018, with the fixes of docs/conventions.md): an error-state
 * Kalman filter whose 20 states are INS2's errors relative to INS1, the misalignment, the
 * time offset and the lever arm between the two INSs,
 *
 *   x = [dV_E dV_N | phi_E phi_N phi_U | dlon dlat | eps_x eps_y eps_z | nab_x nab_y nab_z |
 *        mu_theta mu_gamma mu_psi | dt | r_x r_y r_z]
 *
 * dV: velocity difference INS2 - INS1 [m/s] in n; phi: INS2's platform angles relative to
 * INS1 [rad], C_b2^n' = exp(-[phi x]) C_b1^n C_b2^b1; dlon, dlat: position difference [rad];
 * eps: relative gyro drift in b1 [rad/s]; nab: relative accelerometer bias in b1 [m/s^2] (all
 * three axes: z reaches the horizontal channels on every hill, see docs/filter.md);
 * mu: misalignment error [rad], a rotation vector in b1 about the current estimate
 * (C_b2^b1 = exp([mu x]) C_hat), folded into C_hat once it exceeds 2 arcsec; dt: INS2's time
 * offset [s] (its record tagged t describes the vehicle at t - dt); r: INS2's position relative
 * to INS1 [m] in b1 (both whole values, not errors; either can be held at its configured value:
 * time_offset_sigma_ms = 0, lever_sigma_m = 0, which gives the paper's filter). The measurements are
 * the horizontal velocity difference and the attitude difference, fused as sequential scalar
 * updates. The covariance is kept factorised, P = U D U^T (Bierman's scalar update, Thornton's
 * weighted Gram-Schmidt time update), so float32 keeps the 1e-9 spread of variances that the
 * tilt/bias and platform/misalignment couplings produce. docs/filter.md derives every entry.
 *
 * Frames and angles (docs/conventions.md): n = East-North-Up, b = Right-Forward-Up,
 * C_b^n = Rz(-heading) Rx(pitch) Ry(roll), C_b2^b1 = Rz(dpsi) Rx(dtheta) Ry(dgamma).
 *
 * Scalar type: ta_real is float or double (twinalign/scalar.h), chosen at build time.
 *
 * Errors, across the whole API (this header, bus.h, pair.h, keys.h): a function that can fail
 * returns a ta_status (negative = error, and then nothing was changed); one that returns a
 * count returns it (>= 0) or a negative ta_status (TA_ERR_ARG for NULL arguments); ta_save,
 * whose count is a size_t, returns 0 on error; a void function ignores NULL arguments.
 *
 * Invariants. The core checks the conditions its code relies on with TA_ASSERT (internal.h):
 * off by default; a build that defines TA_ENABLE_ASSERT=1 calls
 * void ta_assert_failed(const char *file, int line, const char *expr), which the integrator
 * provides (the host build and its tests: src/host/assert_fail.c, which aborts).
 */
#ifndef TWINALIGN_H
#define TWINALIGN_H

#include <stddef.h>
#include <stdint.h>

#include "twinalign/scalar.h"

#ifdef __cplusplus
extern "C" {
#endif

#define TA_NX 20 /**< number of filter states */
/** States from TA_NY on are static (x' = noise only: drifts, biases, misalignment). The
 * time update relies on it; states added later (time offset, lever arm) go there too. */
#define TA_NY 7

/** State indices (see the header comment for units). */
enum {
    TA_X_VE = 0, TA_X_VN,
    TA_X_PHI_E, TA_X_PHI_N, TA_X_PHI_U,
    TA_X_DLON, TA_X_DLAT,
    TA_X_EPS_X, TA_X_EPS_Y, TA_X_EPS_Z,
    TA_X_NAB_X, TA_X_NAB_Y, TA_X_NAB_Z,
    TA_X_MU_THETA, TA_X_MU_GAMMA, TA_X_MU_PSI,
    TA_X_DT,
    TA_X_LEV_X, TA_X_LEV_Y, TA_X_LEV_Z
};

/** State groups: first index (TA_X_*) and size (TA_N_*). */
enum {
    TA_X_VEL = TA_X_VE, TA_N_VEL = 2,        /**< velocity difference dV_E, dV_N */
    TA_X_PHI = TA_X_PHI_E, TA_N_PHI = 3,     /**< platform angles */
    TA_X_POS = TA_X_DLON, TA_N_POS = 2,      /**< position difference */
    TA_X_EPS = TA_X_EPS_X, TA_N_EPS = 3,     /**< relative gyro drift */
    TA_X_NAB = TA_X_NAB_X, TA_N_NAB = 3,     /**< relative accelerometer bias */
    TA_X_MU = TA_X_MU_THETA, TA_N_MU = 3,    /**< misalignment error */
    TA_X_LEV = TA_X_LEV_X, TA_N_LEV = 3      /**< lever arm */
};

/** Time tags [us] are valid within +-TA_T_MAX_US (2^61 us, 73,000 years): every difference
 * of two of them fits in 64 bits. ta_step refuses others (TA_ERR_RANGE). */
#define TA_T_MAX_US ((int64_t)1 << 61)

/** Largest time shift of a paired epoch (ta_epoch.ins2_shift_us) [us]: 2^40 us, 12.7 days. */
#define TA_SHIFT_MAX_US ((int64_t)1 << 40)

/** A gap up to this long [s] is propagated (in at most 100 sub-steps); after a longer one the
 * INS error states are re-opened, as on a new time line (ta_rebase), the static states and the
 * estimate kept. */
#define TA_GAP_PROPAGATE_MAX_S 600

/** Result of every call. Negative values are errors; the filter state is then untouched. */
typedef enum {
    TA_OK = 0,
    TA_GAP = 1,              /**< epoch after a gap > max_gap_s: estimate held, time re-anchored,
                                  INS errors propagated (or re-opened past TA_GAP_PROPAGATE_MAX_S),
                                  covariance grown for the gap; the next epoch resumes */
    TA_ERR_ARG = -1,         /**< NULL pointer or invalid configuration value */
    TA_ERR_NOT_FINITE = -2,  /**< a NaN or Inf in the epoch */
    TA_ERR_RANGE = -3,       /**< latitude, attitude, velocity or time tag outside its range */
    TA_ERR_TIME_ORDER = -4,  /**< time tag not after the last accepted epoch */
    TA_ERR_TIME_STEP = -5,   /**< time step below half the nominal period */
    TA_ERR_BLOB_SIZE = -6,   /**< state blob buffer too small, or blob truncated */
    TA_ERR_BLOB_FORMAT = -7, /**< not a twinalign blob, other version or other scalar type */
    TA_ERR_BLOB_CRC = -8     /**< blob corrupt (CRC-32 mismatch) */
} ta_status;

/** Attitude measurement model. */
typedef enum {
    TA_MODEL_DCM = 0,  /**< rotation-vector residual of C_b2^n (C_b1^n C_hat)^T: any attitude */
    TA_MODEL_PAPER = 1 /**< Euler-angle differences, the paper's Eqs. 17-19 (corrected);
                            degrades near pitch +-90 deg, where it skips the update */
} ta_model;

/** Converged, health and stream bits of ta_estimate.flags. */
enum {
    TA_FLAG_CONV_THETA = 1u << 0, /**< sigma(dtheta) below converged_sigma */
    TA_FLAG_CONV_GAMMA = 1u << 1,
    TA_FLAG_CONV_PSI = 1u << 2,
    TA_FLAG_HEALTHY = 1u << 3,    /**< state and covariance finite, variances positive */
    TA_FLAG_INITIALISED = 1u << 4, /**< at least one epoch accepted */
    TA_FLAG_CONV_TIME = 1u << 5,  /**< time offset: sigma below converged_time_offset_ms, or
                                       held at its configured value */
    TA_FLAG_CONV_LEVER = 1u << 6, /**< lever arm: every component's sigma below
                                       converged_lever_m, or held at its configured value */
    TA_FLAG_INCONSISTENT = 1u << 8, /**< the last window's innovations (velocity or attitude)
                                       were larger than the filter's own uncertainty allows
                                       (ta_nis): the data do not support the estimate's sigmas,
                                       and nothing reads converged while this holds */
    TA_FLAG_GATED = 1u << 9,      /**< more than 10 % of the last window's updates (velocity or
                                       attitude) were rejected by the gate */
    TA_FLAG_CHANGE_PENDING = 1u << 10, /**< a calibrated filter's data jumped (a group gated
                                       until re-opened): the mounting, the lever arm and the INS
                                       error states are being estimated anew until the data tell
                                       a change of INS2's mounting from a jump of an INS's own
                                       solution (ta_get_changes); INCONSISTENT is set meanwhile */
    TA_FLAG_MOUNT_CHANGED = 1u << 11, /**< INS2's mounting (or the lever arm) was found changed
                                       (ta_counters.mount_changes) and its new value has not
                                       re-converged yet: nothing reads converged meanwhile */
    TA_FLAG_UNORIENTED = 1u << 12, /**< transfer alignment: the slave's orientation is not yet
                                       found from the data (ta_tx_orient; tx.orientation =
                                       search): nothing reads converged meanwhile, and after
                                       unaligned_after_s TIME_UNALIGNED is set too */
    TA_FLAG_TIME_UNALIGNED = 1u << 7 /**< the time offset is estimated and not converged after
                                       unaligned_after_s of epochs: the two streams could not be
                                       aligned in time (too little motion, or an offset beyond
                                       the coarse search); the misalignment is then not to be
                                       trusted either, and none of its axes reads converged */
};

/**
 * Configuration. Fill with ta_config_default(), then change what differs.
 * Sensor grades are per INS (index 0 = INS1, 1 = INS2) and set the process noise and the
 * initial covariance of the relative drift and bias states.
 */
typedef struct {
    int model;                    /**< a ta_model; default TA_MODEL_DCM */
    ta_real rate_hz;              /**< nominal epoch rate, (0, 10000]; default 200 */
    ta_real max_gap_s;            /**< longer steps re-anchor (TA_GAP); default 0.1 s */
    ta_real gyro_bias_dph[2];     /**< constant drift, 1 sigma [deg/h]; default 0.01 */
    ta_real gyro_arw_dpsh[2];     /**< angle random walk [deg/sqrt(h)]; default 0.001 */
    ta_real gyro_bias_rw_dph_sqrth; /**< drift random walk [deg/h/sqrt(h)]; default 0.001 */
    ta_real accel_bias_ug[2];     /**< constant bias, 1 sigma [micro-g]; default 50 */
    ta_real accel_vrw_ugpshz[2];  /**< velocity random walk [micro-g/sqrt(Hz)]; default 0.2 */
    ta_real accel_bias_rw_ug_sqrts; /**< bias random walk [micro-g/sqrt(s)]; default 0.01 */
    ta_real vel_noise_mps;        /**< velocity-difference noise, per axis [m/s]; default 1e-3 */
    ta_real att_noise_arcsec;     /**< attitude-difference noise, per axis [arcsec]; default 1 */
    ta_real init_vel_sigma_mps;   /**< initial sigma of dV [m/s]; default 0.1 */
    ta_real init_att_sigma_arcsec;/**< initial sigma of phi [arcsec]; default 600 */
    ta_real init_mis_sigma_deg;   /**< initial sigma of mu about the first epoch's attitude
                                       difference [deg]; default 1 */
    ta_real converged_sigma_arcsec; /**< converged flag threshold; default 2 */
    ta_real gate_sigma;           /**< reject a scalar update whose innovation exceeds this many
                                       sigmas; 0 disables; default 6 */
    ta_real reset_after_s;        /**< a measurement gated this long without a break means the
                                       INS outputs jumped (re-alignment, restart): the velocity or
                                       platform-angle states get their initial variance back;
                                       default 1 s */
    ta_real max_speed_mps;        /**< input validation; default 300 */
    uint32_t fuse_every;          /**< fuse the measurements averaged over this many epochs,
                                       1..16 (1 = every epoch, as accurate at 8x the
                                       cost: docs/filter.md); default 8 (25 Hz at 200 Hz) */
    ta_real time_offset_ms;       /**< INS2's time offset dt, prior mean [ms], [-500, 500];
                                       default 0 (conventions: tagged t = true time t - dt) */
    ta_real time_offset_sigma_ms; /**< its prior 1-sigma [ms], [0, 500]; 0 = known: dt held at
                                       time_offset_ms, not estimated; default 20 */
    ta_real lever_m[3];           /**< lever arm r, prior mean [m] in b1 (right, forward, up),
                                       each [-100, 100]; default 0 */
    ta_real lever_sigma_m;        /**< its prior 1-sigma per axis [m], [0, 100]; 0 = known: r
                                       held at lever_m, not estimated; default 5 */
    ta_real converged_time_offset_ms; /**< TA_FLAG_CONV_TIME below this sigma [ms]; 0.5 */
    ta_real converged_lever_m;    /**< TA_FLAG_CONV_LEVER below this sigma [m]; 0.05 */
    ta_real unaligned_after_s;    /**< TA_FLAG_TIME_UNALIGNED after this long [s]; 120 */
    ta_real att_lsb_arcsec[2];    /**< the INS's attitude output resolution (its Euler angles'
                                       LSB) [arcsec], [0, 3600]; 0 = not quantised (default).
                                       Set, the rounding is weighed as the correlated error it
                                       is (docs/filter.md, "Quantised outputs") */
    ta_real vel_lsb_mps[2];       /**< its velocity resolution per NED axis [m/s], [0, 1];
                                       0 = not quantised (default) */
    ta_real consistency_window_s; /**< the consistency monitor's window (ta_nis) [s], [1, 3600];
                                       default 10 */
    ta_real noise_learn_max;      /**< the measurement noise is learnt from the data (nis.h) up to
                                       this many times the configured vel_noise_mps and
                                       att_noise_arcsec (sigma), [1, 1e4]; 1 = as configured,
                                       not learnt; default 100 */
} ta_config;

/** One INS output epoch (the INS output CSV of docs/conventions.md, in SI). */
typedef struct {
    ta_real lat;      /**< geodetic latitude [rad], [-pi/2, pi/2] */
    ta_real lon;      /**< longitude [rad], any finite value (not used by the filter) */
    ta_real alt;      /**< height above the ellipsoid [m], [-1e4, 1e5] */
    ta_real vel[3];   /**< velocity E, N, U [m/s], each |v| <= max_speed_mps */
    ta_real roll;     /**< [rad], [-pi, pi] */
    ta_real pitch;    /**< [rad], [-pi/2, pi/2] */
    ta_real heading;  /**< [rad], clockwise from North, [-2 pi, 2 pi] */
} ta_ins_sample;

/** A paired epoch: both INSs at the same time tag. */
typedef struct {
    int64_t t_us;           /**< time tag [microseconds], strictly increasing */
    ta_ins_sample ins1;     /**< the reference INS */
    ta_ins_sample ins2;     /**< INS2, at the same time tag (interpolated if need be) */
    int has_specific_force; /**< nonzero: f_b1 below is INS1's specific force over the step */
    ta_real f_b1[3];        /**< [m/s^2] in b1; without it the filter uses INS1's velocity rate
                                 with gravity and Coriolis removed */
    int64_t ins2_shift_us;  /**< the time shift the pairing applied [us]: ins2 is INS2's record
                                 tagged t_us + ins2_shift_us (pair.h); 0 = paired by tag. The
                                 filter estimates the offset that remains, and reports the sum
                                 (the first epoch's nonzero shift is the prior mean: the
                                 remaining offset starts at 0); |shift| <= 2^40 us */
} ta_epoch;

/** Counters; they only grow (until ta_init). */
typedef struct {
    uint32_t epochs;          /**< epochs offered to ta_step */
    uint32_t used;            /**< epochs that updated the filter */
    uint32_t rejected_input;  /**< TA_ERR_NOT_FINITE + TA_ERR_RANGE + time errors */
    uint32_t rejected_time;   /**< TA_ERR_TIME_ORDER + TA_ERR_TIME_STEP */
    uint32_t gaps;            /**< TA_GAP epochs */
    uint32_t gated;           /**< scalar updates rejected by the innovation gate */
    uint32_t att_skipped;     /**< attitude updates skipped at a singular attitude (paper model) */
    uint32_t bounded;         /**< variances clamped to their bounds */
    uint32_t resets;          /**< velocity or platform-angle states re-opened after a jump */
    uint32_t updates;         /**< scalar updates offered (gated ones included) */
    uint32_t inconsistent;    /**< consistency windows that closed out of their band */
    uint32_t mount_changes;   /**< changes of INS2's mounting or lever arm detected (change.c) */
    uint32_t ins_jumps;       /**< jumps of an INS's own solution absorbed, the mounting kept */
} ta_counters;

/** Changes of the mounting a filter keeps (the last ones; in its state blob). */
#define TA_CHANGES_KEPT 4

/** A change of INS2's mounting or lever arm noticed in service (ta_get_changes). */
typedef struct {
    int64_t t_us;            /**< the epoch the data jumped at (the group was re-opened) */
    int64_t t_found_us;      /**< the epoch the change was told from a solution jump */
    ta_real before[3];       /**< dtheta, dgamma, dpsi [rad] calibrated before it */
    ta_real after[3];        /**< the same, re-estimated: final once reconverged */
    ta_real lever_before[3]; /**< the lever arm [m] before */
    ta_real lever_after[3];  /**< and after */
    uint32_t reconverged;    /**< 1 once the new mounting's sigmas are below the converged ones */
} ta_change;

/* A filter's test of a jump in its data (math/change.h): part of ta_filter and ta_tx. */
typedef struct {
    uint32_t state;           /* 0 none, 1 telling apart, 2 mounting changed (re-converging) */
    uint32_t quiet;           /* 1: opened by a new time line, no jump to count */
    int64_t t_us;             /* when the data jumped */
    ta_real angle[3], sigma[3], lever[3], sigma_lever[3]; /* the calibration before it */
    uint32_t n;               /* changes found (the last TA_CHANGES_KEPT in kept) */
    ta_change kept[TA_CHANGES_KEPT];
} ta_change_watch;

/** The calibration result. */
typedef struct {
    int64_t t_us;        /**< time tag of the last accepted epoch */
    ta_real angle[3];    /**< dtheta, dgamma, dpsi [rad]: the Euler angles of C_hat */
    ta_real sigma[3];    /**< their 1-sigma [rad] */
    ta_real time_offset; /**< INS2's time offset dt [s] (the coarse shift, if any, included) */
    ta_real sigma_time_offset; /**< its 1-sigma [s]; 0 when held at its configured value */
    ta_real lever[3];    /**< lever arm r [m] in b1 */
    ta_real sigma_lever[3]; /**< its 1-sigma [m]; 0 when held at its configured value */
    uint32_t flags;      /**< TA_FLAG_* */
    ta_real nis[2];      /**< the last consistency window's mean normalised innovation squared,
                              velocity and attitude updates: about 1 when the data fit the
                              model, above ta_nis's band TA_FLAG_INCONSISTENT; 0 before the first
                              window closed */
    ta_real gated_frac[2]; /**< the same window's fraction of updates gated, [0, 1] */
    ta_real noise[2];    /**< the measurement noise in use, learnt (noise_learn_max): velocity
                              [m/s] and attitude [rad] difference noise per axis and epoch (in
                              transfer alignment INS1's); the configured values until learnt */
    ta_counters count;
} ta_estimate;

#define TA_F_MAX 48 /**< nonzero entries of F at most */

/** Nonzero entries of a matrix (internal; here because ta_work holds one). */
typedef struct {
    int n;
    uint8_t row[TA_F_MAX], col[TA_F_MAX];
    ta_real val[TA_F_MAX];
} ta_sparse;

/** A scalar measurement projected onto the factors (internal; ta_work holds one). */
typedef struct {
    ta_real f[TA_NX], v[TA_NX];
    ta_real r, s;
} ta_ud_meas;

/** Scratch of a fusion: not state, never saved, meaningless between calls. It lives in the
 * filter rather than on the stack so that an ECU's stack stays small. */
typedef struct {
    ta_real rows[TA_NY][TA_NX];          /* F's dynamic rows, dense */
    ta_sparse F;                         /* the same, as nonzeros */
    ta_real a[TA_NY][TA_NX], b[TA_NY][TA_NX], w[TA_NY][2 * TA_NY]; /* time update */
    ta_ud_meas z;                        /* scalar update: the projected measurement, */
    ta_real kg[TA_NX];                   /* and its gain */
    ta_real dx[TA_NX], half[TA_NX];      /* state propagation; a fusion's correction (dx) */
    ta_real x0[TA_NX];                   /* a fusion: the state its residuals were taken at */
} ta_work;

/** Covariance factors P = U D U^T, U unit upper triangular, stored by columns:
 * ut[j][i] = U_ij for i <= j (ut[j][j] = 1; entries with i > j are zero). */
typedef struct {
    ta_real ut[TA_NX][TA_NX];
    ta_real d[TA_NX];
} ta_ud;

/**
 * The consistency monitor of one measurement group (velocity or attitude differences): the
 * normalised innovations squared (NIS, nu^2 / s, each clipped at TA_NIS_CLIP) of its scalar
 * updates, gated ones included, summed over a window of consistency_window_s and tested, when
 * the window closes, against the chi-square band of their count (src/core/math/nis.c). Part of
 * the filters' state; read it through ta_estimate / ta_tx_estimate.
 */
typedef struct {
    ta_real sum;        /* clipped NIS of the open window, summed */
    uint32_t n;         /* scalar updates offered in it */
    uint32_t gated;     /* of them, rejected by the gate */
    int64_t t0_us;      /* its start */
    ta_real mean;       /* the last closed window's mean NIS (1 when consistent; 0: none yet) */
    ta_real gated_frac; /* the last closed window's gated fraction */
    uint32_t verdict;   /* of the last closed window: TA_NIS_OUT | TA_NIS_GATED */
    ta_real out_rate;   /* windows out of band, weighted 1/10 each (about the last ten) */
    ta_real white;      /* the white noise learnt from the residuals' differences: its variance
                           per residual (an epoch's; in transfer alignment a record's) */
    uint32_t white_n;   /* differences it is the mean of (saturating: then a running mean) */
    uint32_t chain;     /* residuals held of the current chain of differences (0, 1, 2) */
    ta_real last[3];    /* the chain's previous residual (transfer: posterior) per component */
    ta_real d1[3];      /* its previous first difference (transfer: second differences) */
} ta_nis;

#define TA_QZ_PERIODS 8 /**< rounding patterns are looked for up to this period (quantisation.c) */

/**
 * The filter. Treat as opaque: its layout may change between versions; persist it only
 * through ta_save / ta_restore. 12,400 bytes in double, 6,576 in float (x86-64).
 */
typedef struct {
    ta_config cfg;
    ta_real x[TA_NX];
    ta_ud cov;                /* covariance of x, factorised */
    ta_real q_hat[4];         /* C_b2^b1 estimate as a unit quaternion, scalar first */
    ta_real q_diag[TA_NX];    /* continuous process noise spectral densities */
    ta_real q_pending[TA_NX]; /* static-state process noise not yet added to the factors */
    uint32_t since_noise;     /* epochs since the pending noise was last added */
    uint32_t gated_run[2];    /* consecutive epochs with velocity / attitude updates gated */
    ta_real var_min[TA_NX], var_max[TA_NX];
    int64_t t_last_us;        /* last accepted epoch */
    int64_t t_fused_us;       /* time of the last fusion: the mean time of its epochs */
    ta_real vel1_last[3];     /* INS1 velocity at the last fusion (mean of its epochs) */
    ta_real f_last[3];        /* INS1's specific force in n at the last fusion (the mean of its */
    int f_last_ok;            /* epochs, if they had it): a propagation takes it at its middle */
    int64_t acc_dt_us;        /* sums since the last fusion: time after t_fused_us, */
    ta_real acc_r[5];         /* residuals (dV_E, dV_N, attitude x3), */
    ta_real acc_hv[2][4];     /* velocity rows' sensitivity to dt and r (measurement.c), */
    ta_real acc_ha[3];        /* attitude rows' sensitivity to dt, */
    ta_real acc_f[3];         /* INS1's specific force in n (when epochs carry it), */
    ta_real acc_v[3];         /* INS1's velocity, */
    ta_real acc_c1[3][3];     /* INS1's attitude C_b1^n, */
    ta_real acc_lat, acc_alt; /* INS1's latitude and height */
    uint32_t n_vel, n_att, n_f; /* epochs in those sums (n_vel: all of them) */
    ta_real acc_w[5];         /* the residuals' weights summed (1 per epoch unless quantised) */
    ta_real acc_dvu;          /* INS2's vertical velocity difference summed (vertical_forcing) */
    ta_real qz_prev[2][5];    /* each INS's pitch, roll, heading, v_E, v_N at the last epoch, */
    ta_real qz_nu[2][5];      /* their mean signed change per epoch [LSB], its variance, */
    ta_real qz_var[2][5];
    int16_t qz_hist[2][5][TA_QZ_PERIODS]; /* their last changes [LSB / 256] and how long */
    uint16_t qz_runs[2][5][TA_QZ_PERIODS]; /* each equalled the one m epochs before */
    ta_real jac[3][3];        /* attitude residual Jacobian of the last epoch */
    ta_real e_phi[3][3];      /* derived at each fusion: exp(-[phi x]) */
    ta_real c_est[3][3];      /* derived at each fusion: exp([mu x]) C_hat */
    ta_real r_e[2];           /* measurement variances: velocity, attitude */
    ta_real c1_prev[3][3];    /* INS1's attitude and velocity at the last accepted epoch, */
    ta_real v1_prev[3];       /* for its rates (measurement.c) */
    int prev_ok;              /* they are of the epoch just before (no gap since) */
    ta_real w_mid[3], a_mid[3]; /* INS1's rates over the step to it */
    int mid_ok;               /* they are of the step just before */
    int64_t t_start_us;       /* first epoch of the current calibration (TIME_UNALIGNED) */
    int64_t shift_us;         /* the pairing's time shift the state's dt is relative to */
    ta_nis nis[2];            /* consistency of the velocity / attitude updates (nis.c) */
    ta_change_watch chg;      /* a jump in the data being told apart (filter/change.c) */
    int initialised;
    int rebase;               /* ta_rebase called: the next epoch re-anchors the time */
    ta_counters count;
    ta_work work;             /* scratch */
} ta_filter;

/** Fill cfg with the defaults above (the paper's Table 1 sensors on both INSs). O(1). */
void ta_config_default(ta_config *cfg);

/**
 * Validate cfg and start a fresh filter: no epoch accepted yet. O(n^2).
 * Returns TA_OK, or TA_ERR_ARG for a NULL pointer or an out-of-range value (f untouched).
 */
ta_status ta_init(ta_filter *f, const ta_config *cfg);

/**
 * Feed one paired epoch. Its residuals are averaged with those of the epochs since the last
 * fusion; every cfg.fuse_every-th epoch (and the first, and one after a gap) propagates the
 * state and covariance from the last fusion and fuses the averages, at no loss of accuracy
 * against fusing every epoch (docs/filter.md). Cost: bench/run counts the mean per epoch,
 * bench/ecu_count that of an epoch that fuses and one that only sums, on the Cortex-M.
 * The first accepted epoch initialises C_hat from the attitude difference. O(n^2), n = TA_NX.
 * Returns TA_OK, TA_GAP (accepted, see above), or an error with the state untouched:
 * TA_ERR_ARG (NULL), TA_ERR_NOT_FINITE, TA_ERR_RANGE, TA_ERR_TIME_ORDER, TA_ERR_TIME_STEP.
 * Every call counts in f->count.
 */
ta_status ta_step(ta_filter *f, const ta_epoch *e);

/**
 * Forget the time line: the next accepted epoch, whatever its time tag, continues the
 * calibration as after a gap (TA_GAP): the estimate and the static states (drifts, biases,
 * misalignment) are kept, the epochs summed since the last fusion dropped, and the INS error
 * states (velocity and platform angles) get their initial variance added, since the INSs may
 * have moved on arbitrarily. For a resumed state (ta_restore after a restart, the INS clock
 * on another time base) and for an INS clock that restarted. O(n^2). Counts in count.resets.
 * Returns TA_OK, or TA_ERR_ARG on NULL. Before the first epoch it does nothing.
 */
ta_status ta_rebase(ta_filter *f);

/**
 * A resumed calibration (ta_restore, then ta_rebase, after the host was off): its mounting is
 * re-tested against the data rather than trusted (a unit may have been refitted meanwhile). A
 * calibrated filter keeps its calibration aside and re-opens the mounting and lever arm until
 * the data confirm it (no jump counted) or find it changed (counted, ta_get_changes); nothing
 * reads converged meanwhile (TA_FLAG_CHANGE_PENDING). A gap longer than TA_GAP_PROPAGATE_MAX_S
 * is tested the same way by ta_step itself; an INS clock restart (ta_rebase alone) is not.
 * Returns TA_OK (nothing done on a filter not calibrated or before its first epoch), or
 * TA_ERR_ARG on NULL. O(n^2).
 */
ta_status ta_retest_mounting(ta_filter *f);

/** Nonzero once an epoch has been accepted (ta_init clears it). O(1). NULL gives 0. */
int ta_initialised(const ta_filter *f);

/** Nonzero between ta_rebase and the epoch that starts the new time line. O(1). NULL: 0. */
int ta_rebase_pending(const ta_filter *f);

/** The pairing time shift [us] the filter's state is relative to (that of the epochs it last
 * took, ta_epoch.ins2_shift_us). A resumed filter's pairing should start with it. O(1). 0 for
 * NULL. */
int64_t ta_time_shift(const ta_filter *f);

/** The configuration the filter runs with. O(1). NULL for a NULL f. */
const ta_config *ta_filter_config(const ta_filter *f);

/** The current estimate. O(n^2) (the health check). Before the first epoch: angles 0, flags
 * without INITIALISED.
 * Never NaN or Inf: a state that is not finite reads as angles 0, sigma pi, flags
 * INITIALISED only (not healthy, not converged); the next fusion restarts the calibration. */
void ta_get_estimate(const ta_filter *f, ta_estimate *out);

/** The changes of INS2's mounting the filter found, most recent first: up to max of the last
 * TA_CHANGES_KEPT into out. Returns how many were written (0 for NULL arguments or max <= 0).
 * The one being re-estimated (TA_FLAG_MOUNT_CHANGED) has reconverged 0 and its after the
 * estimate so far. They belong to the calibration: kept in its state blob, forgotten by a
 * restart after a state that was no longer finite (ta_counters.mount_changes counts on).
 * O(TA_CHANGES_KEPT). */
int ta_get_changes(const ta_filter *f, ta_change *out, int max);

/**
 * Compensate INS2's attitude into INS1's body frame with the current estimate:
 * C = C_b2^n C_hat^T, returned as roll, pitch, heading [rad] (heading in [0, 2 pi)).
 * With a perfect estimate and no platform error it equals INS1's attitude (the paper's
 * Fig. 14). O(1). Returns TA_ERR_ARG on NULL.
 */
ta_status ta_compensate(const ta_filter *f, const ta_ins_sample *ins2, ta_real *roll,
                        ta_real *pitch, ta_real *heading);

/** Size in bytes of the state blob of ta_save (fixed for a build). */
size_t ta_blob_size(void);

/**
 * Serialise the whole filter (configuration, state, covariance, estimate, counters) into buf:
 * little-endian, versioned, ending in a CRC-32 (zlib's). O(n^2).
 * Returns the number of bytes written, or 0 if buf is NULL, cap < ta_blob_size(), or the state
 * is not finite (it is never saved).
 */
size_t ta_save(const ta_filter *f, uint8_t *buf, size_t cap);

/**
 * Restore a filter saved by ta_save in a build with the same scalar type and version.
 * The blob is checked whole before f is touched. O(n^2).
 * Returns TA_OK, TA_ERR_ARG (NULL), TA_ERR_BLOB_SIZE (len too short), TA_ERR_BLOB_FORMAT
 * (magic, version, scalar type, or invalid content) or TA_ERR_BLOB_CRC.
 */
ta_status ta_restore(ta_filter *f, const uint8_t *buf, size_t len);

/**
 * INS sample between a and b at weight w in [0, 1] (0 gives a, 1 gives b): linear in
 * position and velocity, along the rotation for attitude (C_a exp(w log(C_a^T C_b))), so
 * an INS2 epoch can be brought to INS1's time tag. Rotation between a and b below pi.
 * O(1). Returns TA_OK, or TA_ERR_ARG on NULL or w outside [0, 1].
 */
ta_status ta_sample_interpolate(const ta_ins_sample *a, const ta_ins_sample *b, ta_real w,
                                ta_ins_sample *out);

/** A short English name of a status code, for logs. Never NULL. */
const char *ta_status_str(ta_status s);

#ifdef __cplusplus
}
#endif

#endif /* TWINALIGN_H */
