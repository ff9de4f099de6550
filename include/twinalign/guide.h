/*
 * twinalign guidance: which manoeuvre the dual-INS filter's data need next, and how long the
 * present motion would take to converge each angle.
 *
 * Why: a calibration drive told "a left and a right turn now" is shorter and repeatable; one told
 * "drive around for ten minutes" is neither. What helps is decided by the filter's own model:
 * a turn rotates the body against the platform angles (and gives centripetal acceleration), an
 * acceleration makes the heading platform angle show in the velocity, a hill or a roll swing
 * turns the body about its other axes. None of it is a rule written here: the guide runs the
 * filter's covariance forward under each candidate manoeuvre and compares.
 *
 * How, per cycle (every period_s of epoch time, once the filter is initialised):
 *  - for each manoeuvre (drive straight on, a left then a right turn, accelerate then brake, a
 *    hill up and down, a roll swing; their sizes below, a car's by default) the filter's
 *    covariance, read at the manoeuvre's start, is propagated over horizon_s in steps of
 *    step_s with the filter's own error dynamics (F from the manoeuvre's attitude, velocity and
 *    specific force), process noise and measurement rows (velocity and attitude differences at
 *    the filter's measured epoch rate and its measurement noise in use, learnt or configured),
 *    one step per ta_guide_step call: bounded cost, spread over the calls;
 *  - each quantity not yet flagged converged (the three angles; the time offset and lever arm
 *    if estimated) scores, per manoeuvre, the fraction of the information it is missing (to
 *    reach its converged sigma) that the manoeuvre would bring: the manoeuvre with the largest
 *    sum is asked; "drive" (carry on) when none does clearly better than driving straight on;
 *    "none" once everything estimated reads converged. The relative gyro drifts and
 *    accelerometer biases have no converged sigma: for each, the manoeuvre that removes most of
 *    its variance is said (best_bias), but the choice is not made for them.
 * The predicted time to converge each angle is the information it still lacks (1/sigma_c^2 -
 * 1/sigma^2) over the rate it gained it at in the recent motion (an average over about the last
 * minute of epoch time, sampled each second): 0 when converged, -1 when that rate is not
 * positive or the time would exceed eta_max_s.
 *
 * Transfer alignment (transfer.h) has no guide: its model differs (a strapdown slave); what it
 * would need is not computed.
 *
 * C99, static memory (the struct), no heap, no OS calls, deterministic; optional at link time
 * (a firmware that never calls ta_guide_init does not link it). Cost: ta_guide_step is one
 * covariance step of O(TA_NY TA_NX^2) at most (bench/run counts it), O(1) between cycles.
 */
#ifndef TWINALIGN_GUIDE_H
#define TWINALIGN_GUIDE_H

#include "twinalign/twinalign.h"

#ifdef __cplusplus
extern "C" {
#endif

/** What the data need next. The values are those of the DBC's Next_Manoeuvre. */
typedef enum {
    TA_MAN_NONE = 0,       /**< everything estimated has converged */
    TA_MAN_TURN = 1,       /**< a left and a right turn (a heading change) */
    TA_MAN_ACCELERATE = 2, /**< accelerate and brake */
    TA_MAN_CLIMB = 3,      /**< a hill: pitch up and down */
    TA_MAN_ROLL = 4,       /**< a roll swing (lane changes, banking) */
    TA_MAN_DRIVE = 5       /**< carry on: no manoeuvre does clearly better than driving on */
} ta_manoeuvre;

/** Manoeuvres a guide compares (TA_MAN_TURN .. TA_MAN_DRIVE). */
#define TA_GUIDE_MANOEUVRES 5
/** Quantities it scores: dtheta, dgamma, dpsi, time offset, lever arm x, y, z. */
#define TA_GUIDE_QUANTITIES 7
/** The relative biases it says a manoeuvre for: gyro drift x, y, z, accelerometer bias x, y, z
 * (INS2's minus INS1's, in b1: the filter's eps and nab). They have no converged sigma: they are
 * not scored and the next manoeuvre is not chosen for them. */
#define TA_GUIDE_BIASES 6

/** The candidate manoeuvres' sizes and the prediction's horizon. */
typedef struct ta_guide_config_s {
    ta_real period_s;       /**< a cycle starts this often [s of epoch time], [1, 600]; 5 */
    ta_real horizon_s;      /**< each manoeuvre's length [s], [2, 120]; 20 */
    ta_real step_s;         /**< the prediction's step [s], [0.1, 10], <= horizon_s / 2; 1 */
    ta_real speed_mps;      /**< the speed manoeuvres are driven at, at least [m/s], [0, 300];
                                 the present speed when higher; 10 */
    ta_real turn_rate_dps;  /**< a turn's yaw rate [deg/s], (0, 90]; 10 (limited by max_accel) */
    ta_real max_accel_mps2; /**< the largest horizontal acceleration [m/s^2], (0, 50]; 3 */
    ta_real accel_mps2;     /**< accelerate / brake [m/s^2], (0, 50]; 1.5 */
    ta_real hill_pitch_deg; /**< a hill's pitch [deg], (0, 45]; 5 */
    ta_real roll_deg;       /**< a roll swing's amplitude [deg], (0, 60]; 2 (a car's lane
                                 changes; an aircraft, a drone or a boat rolls far more) */
    ta_real roll_period_s;  /**< and its period [s], [1, 60]; 4 */
    ta_real eta_max_s;      /**< predicted times beyond this read -1 (never) [s], [60, 1e6];
                                 3600 */
    uint32_t manoeuvres;    /**< those that may be asked: bit (1 << ta_manoeuvre) for turn,
                                 accelerate, climb, roll; drive always may. Default turn,
                                 accelerate and climb (a car: a driver cannot roll it at will) */
} ta_guide_config;

/** The guidance (ta_guide_get). */
typedef struct {
    uint32_t next;         /**< a ta_manoeuvre */
    ta_real eta_s[TA_GUIDE_QUANTITIES]; /**< predicted seconds to converge: dtheta, dgamma,
                                 dpsi, time offset, lever x, y, z; 0 converged (or not
                                 estimated), -1 never under the recent motion */
    ta_real eta_asked_s[TA_GUIDE_QUANTITIES]; /**< the prediction's seconds to converge each
                                 if the manoeuvre asked (next) is driven now: 0 converged (or
                                 not estimated), -1 not within horizon_s */
    uint32_t best[TA_GUIDE_QUANTITIES]; /**< the manoeuvre that helps each most (a
                                 ta_manoeuvre; TA_MAN_NONE when converged or not estimated) */
    ta_real gain[TA_GUIDE_MANOEUVRES][TA_GUIDE_QUANTITIES]; /**< the last cycle's prediction,
                                 per manoeuvre (index ta_manoeuvre - 1) and quantity: the share
                                 of its missing information the manoeuvre brings over
                                 horizon_s, [0, 1], or, if it would converge, 1 plus the share
                                 of the horizon left when it did, (1, 2); 0 for a quantity not
                                 asking */
    uint32_t best_bias[TA_GUIDE_BIASES]; /**< the manoeuvre that shrinks each bias's variance
                                 most (TA_MAN_DRIVE when none does clearly better) */
    ta_real bias_gain[TA_GUIDE_MANOEUVRES][TA_GUIDE_BIASES]; /**< the share of each bias's
                                 variance each manoeuvre removes over horizon_s, [0, 1] */
    uint32_t cycles;       /**< cycles completed; 0: next and best are from no prediction yet */
} ta_guidance;

/** The guide (opaque: fields may change). 4,024 B in float, 7,760 B in double (Cortex-M). */
typedef struct ta_guide_s {
    ta_guide_config cfg;
    ta_guidance out;
    /* the cycle under way */
    int busy;                   /* a cycle is running */
    int man;                    /* its manoeuvre (0 .. TA_GUIDE_MANOEUVRES - 1) */
    int step;                   /* its step */
    int steps;                  /* steps per manoeuvre */
    int64_t next_cycle_us;
    ta_real lat, alt, speed, heading, pitch, roll; /* the motion the manoeuvre starts from */
    ta_real sig0[TA_GUIDE_QUANTITIES];             /* the manoeuvre's starting sigmas */
    ta_real bias0[TA_GUIDE_BIASES];                /* and the biases' variances */
    uint16_t arrived[TA_GUIDE_QUANTITIES];         /* the step each reached its converged
                                                      sigma at (1-based; 0: not yet) */
    uint16_t arrived_at[TA_GUIDE_MANOEUVRES][TA_GUIDE_QUANTITIES]; /* the same, per manoeuvre */
    ta_real gain[TA_GUIDE_MANOEUVRES][TA_GUIDE_QUANTITIES];
    ta_real bias_gain[TA_GUIDE_MANOEUVRES][TA_GUIDE_BIASES];
    ta_real p[TA_NX][TA_NX];    /* the predicted covariance */
    ta_real rows[TA_NY][TA_NX]; /* F's dynamic rows, then Phi's times P */
    ta_sparse F;                /* F as nonzeros (ta_error_dynamics writes both) */
    ta_real phi[TA_NY][TA_NX];  /* Phi's dynamic rows */
    /* the recent motion's information rates */
    int64_t t_last_us, t_tick_us, t_start_us;
    uint32_t epochs_tick;       /* epochs since the last tick */
    ta_real rate_hz;            /* the epoch rate measured (the configured one until then) */
    ta_real info[TA_GUIDE_QUANTITIES], info_rate[TA_GUIDE_QUANTITIES];
    ta_real rate_weight;        /* the rate average's weight so far (its start is unbiased) */
    int have_tick;
    uint32_t flags;             /* the estimate's flags at the last tick */
    ta_real sigma[TA_GUIDE_QUANTITIES]; /* and its sigmas */
    uint32_t pending;           /* the cycle's quantities asking (bit q) */
    uint8_t sigma_estimated[TA_GUIDE_QUANTITIES]; /* the quantities estimated */
    ta_real window_s;           /* the filter's consistency window */
} ta_guide;

/** Fill cfg with the defaults above (a car). O(1). */
void ta_guide_config_default(ta_guide_config *cfg);

/** Start a guide: no guidance yet (next TA_MAN_DRIVE, every eta -1, cycles 0). O(1). Returns
 * TA_OK, or TA_ERR_ARG for NULL or a value outside its range (g untouched). */
ta_status ta_guide_init(ta_guide *g, const ta_guide_config *cfg);

/**
 * Call after each ta_step that accepted e (TA_OK or TA_GAP): samples the information rates once
 * per second of epoch time and advances the prediction by one step (a cycle of
 * TA_GUIDE_MANOEUVRES x horizon_s / step_s calls ends with a new guidance). Reads f, never
 * changes it. O(TA_NY TA_NX^2) at a prediction step, O(TA_NX^2) at a tick (the sigmas), O(1)
 * otherwise. Returns TA_OK, or TA_ERR_ARG for NULL (nothing done). An epoch not after the last
 * one (a new time line) restarts the rates' average.
 */
ta_status ta_guide_step(ta_guide *g, const ta_filter *f, const ta_epoch *e);

/**
 * The guidance as of the last cycle and tick, into out, brought up to the estimate's flags
 * (the filter's TA_FLAG_* now, ta_get_estimate's; 0 to take them as of the last tick): a
 * quantity flagged converged reads 0 and TA_MAN_NONE at once, one no longer flagged is not read
 * converged (its time: the consistency window), and next is TA_MAN_NONE exactly when every
 * estimated quantity is flagged (TA_MAN_DRIVE until the next cycle otherwise). O(1).
 * TA_ERR_ARG for NULL.
 */
ta_status ta_guide_get(const ta_guide *g, uint32_t flags, ta_guidance *out);

/** The manoeuvre's word in the estimate CSV and the status line: "none", "turn", "accelerate",
 * "climb", "roll", "drive"; "?" for another value. Never NULL. */
const char *ta_manoeuvre_name(uint32_t m);

#ifdef __cplusplus
}
#endif

#endif /* TWINALIGN_GUIDE_H */
