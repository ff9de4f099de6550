/*
 * twinalign transfer alignment: INS2 is a raw IMU (angular and velocity increments), its
 * strapdown runs inside the filter and is corrected by it after every update.
 *
 * Why: the commonest real pairing is a master INS (INS1, navigation output at 10-200 Hz) and a
 * slave that delivers only increments, a MEMS IMU with gyro biases of hundreds of deg/h. Run
 * freely such a slave leaves every linear regime within seconds, so the dual-INS filter
 * (twinalign.h) cannot take it. Here the slave's attitude and velocity are mechanised at the
 * IMU rate from INS1's position, and the measurement at every INS1 epoch (attitude and
 * velocity, three axes each) corrects them, with the gyro and accelerometer biases, the
 * misalignment, the time offset and the lever arm (closed loop: the error state is folded into
 * the slave's solution and zeroed after every update).
 *
 * States (an error state; indices TA_TX_*; docs/filter.md, "Transfer alignment", derives F and H):
 *
 *   x = [phi_E phi_N phi_U | dv_E dv_N dv_U | dbg_x dbg_y dbg_z | dba_x dba_y dba_z |
 *        mu_theta mu_gamma mu_psi | ddt | dr_x dr_y dr_z]
 *
 * phi: the slave's attitude error [rad] in n, C_hat_b2^n = (I - [phi x]) C_b2^n; dv: its
 * velocity error [m/s] in n; dbg, dba: the gyro [rad/s] and accelerometer [m/s^2] biases left
 * in its compensated increments, in b2 (true minus estimated); mu: the misalignment error [rad],
 * a rotation vector in b1, C_b2^b1 = exp([mu x]) C_hat; ddt: the time offset's error [s]; dr:
 * the lever arm's error [m] in b1. The time offset and lever arm follow docs/conventions.md:
 * INS2's (the IMU's) sample tagged t is of INS1's time t - dt; r is INS2's position from INS1 in
 * b1. Either may be held (tx.time_offset_sigma_ms = 0, tx.lever_sigma_m = 0).
 *
 * The slave strapdown, per IMU sample (bias-compensated increments over (t_prev, t]): attitude
 * with the two-sample coning correction, velocity with the rotation and two-sample sculling
 * corrections, earth and transport rate, normal gravity and Coriolis from INS1's latest
 * position and the slave's velocity. The covariance is kept factorised, P = U D U^T, as in the
 * dual-INS filter (float keeps the near-unit correlation of the slave's attitude error with the
 * misalignment, which a full P in float loses: a float run with a full P ended 9,000 arcsec off
 * at a 9 arcsec sigma), propagated at every sample (Thornton, Phi = I + F T + F^2 T^2 / 2, Q
 * from the IMU's noise densities); the six measurement rows are fused one scalar at a time
 * (Bierman) with an innovation gate.
 *
 * Time: INS1's record tagged t1 is compared with the slave at its time t1 + dt_hat, read off a
 * history of the slave's solution (TA_TX_HIST entries, at most every 5 ms of IMU time: some
 * 320 ms back); a record whose time the slave has not reached waits (TA_TX_PENDING of them).
 *
 * Same conventions as twinalign.h: C99, no heap, no OS calls, no global state, deterministic;
 * errors are negative ta_status values and leave the filter unchanged; NULL arguments give
 * TA_ERR_ARG.
 */
#ifndef TWINALIGN_TRANSFER_H
#define TWINALIGN_TRANSFER_H

#include <stddef.h>
#include <stdint.h>

#include "twinalign/pair.h"
#include "twinalign/twinalign.h"

#ifdef __cplusplus
extern "C" {
#endif

#define TA_TX_NX TA_NX /**< states of the transfer-alignment filter: 19 and a spare (the
                             factor routines are sized for TA_NX = 20) */

enum {
    TA_TX_PHI = 0,  /**< phi_E, phi_N, phi_U */
    TA_TX_VEL = 3,  /**< dv_E, dv_N, dv_U */
    TA_TX_BG = 6,   /**< gyro bias x, y, z (b2) */
    TA_TX_BA = 9,   /**< accelerometer bias x, y, z (b2) */
    TA_TX_MU = 12,  /**< mu_theta, mu_gamma, mu_psi (b1: right, forward, up) */
    TA_TX_DT = 15,  /**< time offset */
    TA_TX_LEV = 16, /**< lever arm x, y, z (b1) */
    TA_TX_EPS_U = 19 /**< INS1's own heading error, about up in n [rad]: an aided solution's
                          heading wanders (tx.master_heading_sigma_deg; 0: held at 0) */
};

#define TA_TX_HIST 64   /**< slave history entries (ring) */
#define TA_TX_PENDING 8 /**< INS1 records waiting for the slave */

/** Configuration: fill with ta_tx_config_default (the "tx." keys of twinalign/keys.h), then
 * change what differs. Ranges: those of the key table; ta_tx_init refuses others. */
typedef struct {
    ta_real imu_rate_hz;          /**< the IMU's nominal rate [Hz], [50, 1000]; default 100 */
    ta_real gyro_bias_dph;        /**< slave gyro bias prior 1-sigma [deg/h]; default 1000 */
    ta_real accel_bias_mg;        /**< slave accelerometer bias prior 1-sigma [mg]; default 10 */
    ta_real master_gyro_bias_dph; /**< INS1's own gyro bias, 1 sigma [deg/h]; default 0.01 */
    ta_real master_accel_bias_ug; /**< INS1's own accelerometer bias, 1 sigma [ug]; default 50.
                                       The slave's biases are seen against INS1's motion, which
                                       carries INS1's errors: their sigmas (ta_tx_biases) include
                                       these */
    ta_real gyro_arw_dpsh;        /**< slave angle random walk [deg/sqrt(h)]; default 0.3 */
    ta_real accel_vrw_ugpshz;     /**< slave velocity random walk [ug/sqrt(Hz)]; default 100 */
    ta_real gyro_bias_rw_dph_sqrth; /**< gyro bias random walk [deg/h/sqrt(h)]; default 20 */
    ta_real accel_bias_rw_ug_sqrts; /**< accelerometer bias random walk [ug/sqrt(s)]; default 20 */
    ta_real vel_noise_mps;        /**< INS1 velocity noise per axis [m/s]; default 0.005 */
    ta_real att_noise_arcsec;     /**< INS1 attitude noise per axis [arcsec]; default 5 */
    ta_real init_att_sigma_deg;   /**< slave attitude error at start, beyond the misalignment's
                                       (INS1's attitude and the start's time mismatch) [deg];
                                       default 1 */
    ta_real init_vel_sigma_mps;   /**< slave velocity error at start [m/s]; default 0.5 */
    ta_real init_mis_sigma_deg;   /**< misalignment prior 1-sigma [deg]; default 3 */
    ta_real time_offset_ms;       /**< dt prior mean [ms], [-1000, 1000]; default 0. The IMU's
                                       tags are shifted by it; the dt state is what remains */
    ta_real time_offset_sigma_ms; /**< dt prior 1-sigma [ms], [0, 200], 0 = held; default 30.
                                       Estimated, a coarse search runs too (ta_tx, "Time") */
    ta_real lever_m[3];           /**< lever arm prior mean [m] in b1; default 0 */
    ta_real lever_sigma_m;        /**< lever arm prior 1-sigma per axis [m], 0 = held; default 1 */
    ta_real converged_sigma_arcsec; /**< misalignment converged below this sigma; default 30 */
    ta_real converged_time_offset_ms; /**< default 1 */
    ta_real converged_lever_m;    /**< default 0.05 */
    ta_real gate_sigma;           /**< innovation gate [sigmas], 0 = off; default 6 */
    ta_real max_gap_s;            /**< an IMU step longer than this restarts the slave from the
                                       next INS1 record (estimate kept); default 0.1 */
    ta_real max_speed_mps;        /**< input validation; default 300 */
    ta_real consistency_window_s; /**< the consistency monitor's window (ta_nis) [s], [1, 3600];
                                       default 10 */
    ta_real noise_learn_max;      /**< INS1's noise is learnt from the data (nis.h) up to this many
                                       times vel_noise_mps and att_noise_arcsec (sigma), [1, 1e4];
                                       1 = not learnt; default 100 */
    ta_real unaligned_after_s;    /**< TA_FLAG_TIME_UNALIGNED after this long [s] of fused records
                                       with the coarse search undecided or dt not converged;
                                       [1, 1e6]; default 60 */
    ta_real master_heading_sigma_deg; /**< INS1's heading error, 1 sigma [deg], [0, 10]: an aided
                                       solution's (a flight controller's, a GNSS-aided INS's)
                                       wanders by this over master_heading_tau_s, and what the
                                       drive cannot tell from the mounting's dpsi stays in dpsi's
                                       sigma; 0 = INS1's heading taken as exact (a navigation
                                       INS; the paper's free-inertial master); default 0 */
    ta_real master_heading_tau_s; /**< its correlation time [s], [1, 1e5]; default 60 */
    ta_real mount_deg[3];         /**< the nominal mounting C_b2^b1 [deg] as the estimate's Euler
                                       angles (dtheta [-90, 90], dgamma and dpsi [-180, 180];
                                       conventions.md): the fine filter starts from it, within
                                       init_mis_sigma_deg; default 0 (the slave's axes right,
                                       forward, up as INS1's) */
    int orientation;              /**< TA_TX_ORIENT_SEARCH (default): the slave's orientation
                                       is found from the data (ta_tx_orient) and nothing reads
                                       converged before; TA_TX_ORIENT_NOMINAL: mount_deg is
                                       trusted to within init_mis_sigma_deg (a known bracket) */
} ta_tx_config;

/** tx.orientation. */
enum {
    TA_TX_ORIENT_SEARCH = 0,  /**< the coarse stage runs (the default) */
    TA_TX_ORIENT_NOMINAL = 1  /**< the nominal mounting is trusted: no coarse stage */
};

/** The coarse stage's outcome (ta_tx_orient.state). */
enum {
    TA_TX_ORIENT_SEARCHING = 0, /**< not decided: the time base not settled, too little rotation,
                                     or rates that do not fit one */
    TA_TX_ORIENT_FOUND = 1,     /**< decided: q holds the slave's orientation */
    TA_TX_ORIENT_GIVEN = 2      /**< not run: tx.orientation = nominal (or a restored state) */
};

/**
 * The coarse stage of the slave's orientation (transfer/orient.c). Why: the fine filter is
 * linearised about its mounting and takes errors of a few degrees (its prior,
 * init_mis_sigma_deg); a slave mounted sideways or upside down is 90-180 deg from any nominal.
 * Pairs of INS1's rotation rate and specific force (b1, from records at least 90 ms apart: a
 * faster master's are joined) and the slave's raw ones (b2, the IMU's increments before any bias
 * estimate, at the middle of the pair's interval) are summed; each group is centred, so a
 * constant gyro or accelerometer bias cancels; the rotation C_b2^b1 that best maps one set onto
 * the other is Wahba's problem, solved by Davenport's q-method (math/wahba.h), each group
 * weighted by its residual's variance. Its predicted error covariance (the inverse of the
 * information the pairs carry about a small rotation, each group's inflated by
 * (1 + rho) / (1 - rho) for the lag-one correlation rho of its residuals: a lever arm's or a
 * lag's error is smooth, and counted as independent made the prediction 10-20 times too small)
 * says when the rotation seen so far fixes all three axes: one axis of rotation and a level
 * drive leave the rotation about it open, and that shows as a small eigenvalue. The stage
 * decides once the time base is settled (the coarse time search found, or the offset held; when
 * the search moves the base the pairs are dropped), at least TX_ORIENT_MIN_PAIRS pairs are in,
 * the rates fit a rigid rotation (residual below a third of their spread) and the worst axis's
 * predicted 1-sigma is a sixth of init_mis_sigma_deg. If the mounting the calibration started
 * from is then further than twice init_mis_sigma_deg from it, the calibration restarts from it
 * (counted reoriented): the fine filter ran outside its linearisation meanwhile, whatever its
 * mounting came to. Memory: the sums below; O(1) per record, O(1) per solve (two 4x4 and a 3x3
 * Jacobi eigen-decomposition, at most once per second of records).
 */
typedef struct {
    int64_t t1_prev_us;       /* INS1's previous record served: its tag (attitude, velocity below) */
    int64_t t_solve_us;       /* the next solve at or after this record tag */
    int64_t t_found_us;       /* the record at which it was found */
    ta_real n;                /* pairs taken */
    ta_real s1[2][3], s2[2][3];   /* per group (0 rate, 1 specific force): sums of INS1's (b1)
                                     and the slave's (b2) vectors */
    ta_real s12[2][3][3];     /* sums of a b^T (a INS1's, b the slave's) */
    ta_real s22[2][3][3];     /* sums of b b^T */
    ta_real s11[2];           /* sums of |a|^2 */
    ta_real l12[2][3][3], l21[2][3][3]; /* lag-one sums: a_k b_(k-1)^T and a_(k-1) b_k^T */
    ta_real l11[2], l22[2];   /* a_k . a_(k-1), b_k . b_(k-1) */
    ta_real a_prev[2][3], b_prev[2][3]; /* the last pair's vectors */
    ta_real n_lag;            /* lag-one products taken (pairs that follow a pair) */
    ta_real q[4];             /* the orientation found, C_b2^b1 (scalar first) */
    ta_real sigma;            /* its predicted 1-sigma, worst axis [rad] */
    ta_real fit;              /* the rates' residual over their spread (rms ratio) at the last solve */
    ta_real c1_prev[3][3];    /* INS1's previous record served: attitude, velocity */
    ta_real v1_prev[3];
    int state;                /* TA_TX_ORIENT_* */
    int restart;              /* found far from the calibration's start: restart from q */
    int solve_due;            /* a solve to make once the records are served */
    int have_prev;            /* t1_prev_us, c1_prev and v1_prev hold a record */
    int paired;               /* the last record made a pair (the next one's lag-one products) */
} ta_tx_orient;

/** One IMU sample: increments over (t_prev, t_us], INS2's body axes (right, forward, up). */
typedef struct {
    int64_t t_us;     /**< end of the interval [us], strictly increasing, |t| < TA_T_MAX_US */
    ta_real dang[3];  /**< angular increment [rad], each |.| <= 1 */
    ta_real dvel[3];  /**< velocity increment [m/s] (specific force integrated), |.| <= 100 */
} ta_imu_sample;

/** Counters of the transfer filter (they only grow until ta_tx_init). */
typedef struct {
    uint32_t imu;        /**< IMU samples offered */
    uint32_t imu_used;   /**< ... that moved the slave (after its start) */
    uint32_t master;     /**< INS1 records offered */
    uint32_t fused;      /**< ... fused */
    uint32_t too_old;    /**< ... whose time the history no longer held (dropped) */
    uint32_t overflow;   /**< ... dropped: TA_TX_PENDING records already waiting */
    uint32_t rejected;   /**< inputs refused (range, NaN, time order) */
    uint32_t gaps;       /**< IMU gaps (the slave restarted) */
    uint32_t gated;      /**< scalar updates rejected by the innovation gate */
    uint32_t bounded;    /**< variances clamped */
    uint32_t restarts;   /**< the whole filter restarted: its state was no longer finite */
    uint32_t updates;    /**< scalar updates offered (gated ones included) */
    uint32_t inconsistent; /**< consistency windows that closed out of their band */
    uint32_t reopened;   /**< the slave restarted from INS1 (as after a gap): a consistency
                              window with most of its updates gated */
    uint32_t realigned;  /**< the calibration restarted on the time base the coarse search found */
    uint32_t mount_changes; /**< changes of the slave's mounting or lever arm found (change.c) */
    uint32_t ins_jumps;  /**< jumps in the data absorbed, the mounting kept (INS1's solution) */
    uint32_t reoriented; /**< the calibration restarted on the orientation the coarse stage found */
} ta_tx_counters;

/** A point of the slave's history. */
typedef struct {
    int64_t t_us;
    ta_real q[4];       /* C_hat_b2^n, scalar first */
    ta_real v[3];       /* velocity [m/s] in n */
    ta_real w_n[3];     /* body rate w_nb in n [rad/s] (compensated) */
    ta_real a_n[3];     /* acceleration dv/dt in n [m/s^2] */
    ta_real f_n[3];     /* specific force in n [m/s^2] */
    ta_real w_raw[3];   /* the IMU's raw rate [rad/s] (b2, no bias removed): the coarse stage's */
} ta_tx_point;

/** The transfer filter. Treat as opaque. */
typedef struct ta_tx_s {
    ta_tx_config cfg;
    /* the time base, kept when the filter restarts (before x) */
    int have1_prev;               /* here and below: an order without padding in either type */
    ta_coarse coarse;             /* the coarse search: the IMU's rates against INS1's */
    int64_t shift_us;             /* the IMU's sample tagged t counts as of t - shift */
    int64_t t1_prev_us;
    int64_t t_first_us;           /* the first record fused on this time base (UNALIGNED) */
    ta_real c1_prev[3][3];        /* INS1's last record while the coarse search runs, for its rate */
    int have_first;
    ta_tx_orient orient;          /* the coarse stage of the slave's orientation (kept across
                                     restarts, reset with the time base) */
    ta_real q_start[4];           /* the mounting a calibration starts from: the nominal, then
                                     the orientation found */
    ta_real x[TA_TX_NX];
    ta_ud cov;                    /* covariance of x, factorised */
    ta_work work;                 /* scratch of the factor routines; meaningless between calls */
    ta_real h[TA_TX_NX], hval[TA_TX_NX]; /* scratch of a scalar update: its row, its nonzeros */
    int hidx[TA_TX_NX];
    ta_tx_point sp;               /* scratch: the slave at a record's time */
    ta_real q_pending[TA_TX_NX];  /* static-state noise not yet added to the factors */
    uint32_t since_noise;         /* IMU samples since it was last added */
    ta_real var_min[TA_TX_NX], var_max[TA_TX_NX];
    /* the slave's solution and compensation */
    int started;            /* the slave runs (initialised from an INS1 record) */
    int have_imu;           /* an IMU sample seen: t_imu_us and the last increments valid */
    int64_t t_imu_us;       /* last IMU sample */
    ta_real q[4];           /* C_hat_b2^n */
    ta_real v[3];
    ta_real bg[3], ba[3];   /* bias estimates [rad/s], [m/s^2] (b2) */
    ta_real q_mis[4];       /* C_hat_b2^b1 */
    ta_real dt;             /* time offset estimate [s] */
    ta_real eps_u;          /* INS1's heading error estimate [rad] (TA_TX_EPS_U) */
    ta_real lever[3];       /* lever arm estimate [m] (b1) */
    ta_real dang_prev[3], dvel_prev[3]; /* previous compensated increments (coning, sculling) */
    ta_real lat, alt;       /* INS1's latest position (gravity, earth and transport rate) */
    /* history and pending INS1 records */
    ta_tx_point hist[TA_TX_HIST];
    uint32_t hist_n, hist_head;  /* entries held; index of the newest */
    int64_t hist_every_us;       /* an entry at most this often */
    struct {
        int64_t t_us;
        ta_ins_sample s;
    } pend[TA_TX_PENDING];
    uint32_t pend_n;
    ta_tx_counters count;
    int64_t t_fused_us;     /* INS1 tag of the last fused record */
    int have_master;        /* an INS1 record was taken: t_master_us valid */
    int64_t t_master_us;    /* the last INS1 record's tag */
    ta_nis nis[2];          /* consistency of the velocity / attitude updates (nis.c) */
    int restart_slave;      /* a lock-out seen: the slave restarts at the next IMU sample */
    ta_change_watch chg;    /* a jump in the data being told apart (transfer/change.c) */
    int resumed;            /* restored: the slave's next start tests the mounting (quietly) */
    int gated_run[2];       /* velocity / attitude: the last record had an update gated */
    int64_t gated_since_us[2]; /* the first record of that run */
} ta_tx;

/** The defaults of every "tx." key. */
void ta_tx_config_default(ta_tx_config *cfg);

/** Slave IMU grades (the host key tx.slave_grade): typical turn-on biases and noise of a class. */
typedef enum {
    TA_TX_CONSUMER = 0,  /**< phone and drone MEMS: gyro bias 2 deg/s (7200 deg/h), accel 50 mg,
                              ARW 0.5 deg/sqrt(h), VRW 300 ug/sqrt(Hz), bias walks 100 / 100 */
    TA_TX_INDUSTRIAL,    /**< the defaults: 1000 deg/h, 10 mg, 0.3, 100, 20 / 20 */
    TA_TX_TACTICAL,      /**< 10 deg/h, 1 mg, 0.1, 50, 1 / 5 */
    TA_TX_NAVIGATION     /**< 0.01 deg/h, 0.05 mg, 0.002, 5, 0.001 / 0.1 */
} ta_tx_grade;

/** Set the slave's bias priors and noise (gyro_bias_dph, accel_bias_mg, gyro_arw_dpsh,
 * accel_vrw_ugpshz, gyro_bias_rw_dph_sqrth, accel_bias_rw_ug_sqrts) from a grade; each may
 * then be set on its own. Nothing else changes. TA_ERR_ARG for NULL or an unknown grade. O(1). */
int ta_tx_config_grade(ta_tx_config *cfg, ta_tx_grade grade);

/** First problem of cfg (the name of a key out of its range), or NULL if it is valid. */
const char *ta_tx_config_problem(const ta_tx_config *cfg);

/**
 * A bracket known by its axes (the host key tx.axes): where the slave's x, y and z point on the
 * vehicle, three letters of r, l, f, b, u, d (INS1's right, forward, up and their opposites),
 * each direction once and right-handed: "rfu" as INS1, "flu" x forward, y left, z up (a
 * consumer IMU's usual axes), "frd" forward, right, down. Sets mount_deg to that rotation in the
 * estimate's Euler form and orientation to TA_TX_ORIENT_NOMINAL; nothing else changes. O(1).
 * Returns TA_OK, or TA_ERR_ARG (NULL, or not such a mapping: cfg unchanged).
 */
int ta_tx_config_axes(ta_tx_config *cfg, const char *axes);

/**
 * The slave's orientation as the coarse stage has it (ta_tx_orient): C_b2^b1 in the estimate's
 * Euler form, angle = (dtheta, dgamma, dpsi) [rad], and its predicted worst-axis 1-sigma [rad]
 * (pi before a solve) for TA_TX_ORIENT_FOUND; the nominal mounting for TA_TX_ORIENT_GIVEN; the
 * last solve's for TA_TX_ORIENT_SEARCHING. Returns the stage's state (TA_TX_ORIENT_*), or
 * TA_ERR_ARG for NULL arguments. O(1).
 */
int ta_tx_orientation(const ta_tx *f, ta_real angle[3], ta_real *sigma);

/**
 * Start a filter: the slave not yet running, the priors of cfg. O(TA_TX_NX^2).
 * Returns TA_OK, or TA_ERR_ARG (NULL, or cfg invalid: ta_tx_config_problem).
 */
int ta_tx_init(ta_tx *f, const ta_tx_config *cfg);

/**
 * One IMU sample: the slave mechanised over it and the covariance propagated, then every
 * waiting INS1 record whose time the slave has reached fused. Before the first INS1 record
 * the sample only sets the time. O(TA_TX_NX^2) per sample, plus a fusion's O(TA_TX_NX^2) per
 * record fused.
 * Returns TA_OK; TA_GAP when the step exceeds max_gap_s (the slave stops and restarts from the
 * next INS1 record: attitude, velocity and their covariance anew, biases, misalignment, time
 * offset and lever arm kept); TA_ERR_NOT_FINITE, TA_ERR_RANGE (an increment beyond its bound,
 * time beyond TA_T_MAX_US), TA_ERR_TIME_ORDER (not after the last sample), TA_ERR_TIME_STEP
 * (shorter than half the nominal period) with nothing changed.
 */
int ta_tx_imu(ta_tx *f, const ta_imu_sample *s);

/**
 * One INS1 record tagged t_us (the time base). The first one starts the slave (C_hat_b2^n =
 * C_b1^n C_hat_b2^b1 and INS1's velocity at the lever arm). A later one is fused at once if the
 * slave has passed t_us + dt_hat (from the history; TA_OK, counted too_old and dropped if the
 * history no longer reaches back), otherwise it waits (dropped, counted overflow, when
 * TA_TX_PENDING already wait). O(TA_TX_NX^2) per fusion.
 * Returns TA_OK, or TA_ERR_NOT_FINITE, TA_ERR_RANGE (ta_ins_sample's ranges), TA_ERR_TIME_ORDER
 * (not after the last INS1 record) with nothing changed.
 */
int ta_tx_master(ta_tx *f, int64_t t_us, const ta_ins_sample *m);

/**
 * The estimate: misalignment (Euler angles of C_hat_b2^b1 and their sigmas), time offset and
 * lever arm with sigmas, flags (TA_FLAG_CONV_* against the tx thresholds, only while healthy
 * and consistent; TA_FLAG_HEALTHY; TA_FLAG_INITIALISED once a record was fused;
 * TA_FLAG_INCONSISTENT and TA_FLAG_GATED of the consistency monitor, with nis[] and
 * gated_frac[] of its last window: index 0 velocity, 1 attitude, as in the dual filter). A state that is no longer
 * finite never reads as an estimate: angles 0, sigmas pi, not healthy, nothing converged; the
 * next sample or record restarts the filter (priors, the slave stopped; counted restarts).
 * TA_FLAG_CHANGE_PENDING and TA_FLAG_MOUNT_CHANGED of the change test (ta_tx_get_changes).
 * TA_FLAG_UNORIENTED while the coarse stage searches the slave's orientation (ta_tx_orient):
 * the angles are the fine filter's, their sigmas pi, nothing converged, and after
 * unaligned_after_s of fused records TA_FLAG_TIME_UNALIGNED as well.
 * The counters the dual filter's mean the same are filled from ta_tx_counters (used = fused,
 * gated, updates, inconsistent, resets = reopened, rejected_input = rejected, mount_changes,
 * ins_jumps); the others are zero. O(TA_TX_NX^2).
 */
int ta_tx_estimate(const ta_tx *f, ta_estimate *out);

/** The changes of the slave's mounting the filter found, most recent first (as ta_get_changes;
 * a lock-out of a calibrated filter is tested as in the dual-INS filter: the mounting and lever
 * arm re-opened with the slave's restart, TA_FLAG_CHANGE_PENDING until the data tell a moved
 * slave from a jump of INS1's solution). Returns how many were written; 0 for NULL arguments or
 * max <= 0. O(TA_CHANGES_KEPT). */
int ta_tx_get_changes(const ta_tx *f, ta_change *out, int max);

/** The time base: the IMU's sample tagged t counts as of t - shift [us] (the prior's mean,
 * then what the coarse search found); the time offset of ta_tx_estimate is this plus the dt
 * state. A feeder that merges stored streams feeds the IMU's sample tagged t with INS1's
 * records up to t - shift (twinalign's runner does). 0 for NULL. O(1). */
int64_t ta_tx_time_shift(const ta_tx *f);

/** The bias estimates with their sigmas: gyro [rad/s] and accelerometer [m/s^2], b2. The
 * sigmas are the filter's with INS1's own bias grade (master_*_bias) added in quadrature: the
 * slave is corrected to INS1's motion, INS1's errors included. While the slave's orientation is
 * not found (TA_FLAG_UNORIENTED) the sigmas read 1 rad/s and 10 m/s^2: the estimates may have
 * been fitted to a slave turned far from the mounting the filter assumes. */
int ta_tx_biases(const ta_tx *f, ta_real bg[3], ta_real sigma_bg[3], ta_real ba[3],
                 ta_real sigma_ba[3]);

/** The slave's attitude compensated into INS1's frame, C_hat_b2^n C_hat_b2^b1^T, as roll,
 * pitch, heading [rad] (conventions.md). TA_ERR_ARG before the slave started. */
int ta_tx_attitude(const ta_tx *f, ta_real *roll, ta_real *pitch, ta_real *heading);

/** Size in bytes of the calibration blob of ta_tx_save (fixed for a build). */
size_t ta_tx_blob_size(void);

/**
 * Serialise what outlives a restart into buf: the configuration, the misalignment, time offset,
 * lever arm and bias estimates, the covariance of the states from the biases on (the trailing
 * block of the factors), the counters and the last fusion's tag; little-endian, versioned
 * ("TATX"), ending in a CRC-32 (zlib's). The slave's attitude and velocity are not in it. O(n^2).
 * Returns the number of bytes written, or 0 if an argument is NULL, cap < ta_tx_blob_size(),
 * or the state is not finite (it is never saved).
 */
size_t ta_tx_save(const ta_tx *f, uint8_t *buf, size_t cap);

/**
 * Start f from a blob of ta_tx_save (same scalar type and version), checked whole before f is
 * touched: as ta_tx_init with the blob's configuration, then the calibration restored. The slave
 * starts from the next INS1 record (as after an IMU gap), on a new time line (any first IMU
 * sample and INS1 record are taken); the biases keep their means but reopen to their prior
 * variances (a MEMS IMU's turn-on bias changes between power-ups); the misalignment, time
 * offset and lever arm keep theirs, and the estimate reads as initialised. O(n^2).
 * Returns TA_OK, TA_ERR_ARG (NULL), TA_ERR_BLOB_SIZE (len too short), TA_ERR_BLOB_FORMAT
 * (magic, version, scalar type, an invalid configuration, a value out of its range: a
 * misalignment quaternion off unit norm, a time offset beyond 1 s, a lever arm beyond 100 m, a
 * variance not in (0, 1e6]) or TA_ERR_BLOB_CRC.
 */
int ta_tx_restore(ta_tx *f, const uint8_t *buf, size_t len);

/** Whether two configurations are the same, value for value (a restored calibration is only
 * taken under the settings it was saved with). NULL gives 0. O(1). */
int ta_tx_config_equal(const ta_tx_config *a, const ta_tx_config *b);

#ifdef __cplusplus
}
#endif

#endif /* TWINALIGN_TRANSFER_H */
