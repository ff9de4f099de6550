/* Telling a moved mounting from a jumped solution: the test both filters run on their estimate
 * after a jump in their data (filter/change.c, transfer/change.c re-open their states and fuse
 * the kept calibration back; this keeps the calibration aside, decides and keeps the record).
 *
 * The estimate after the jump rests on the data after it, the kept one on the data before: their
 * difference over the sum of their variances is chi-square with 3 degrees of freedom per group
 * (the misalignment axes, the lever arm; within a group taken independent, as the filters'
 * axes nearly are). Beyond TA_WATCH_CHI2 (p = 1e-5) for either group once the new estimate
 * settled, or beyond TA_WATCH_CHI2_EARLY before, the mounting changed. */
#ifndef TWINALIGN_CHANGE_H
#define TWINALIGN_CHANGE_H

#include "twinalign/twinalign.h"

#define TA_WATCH_CHI2 TA_R(25.9)
/** Beyond this a change is found at once, before the new estimate settled (a 10-sigma jump). */
#define TA_WATCH_CHI2_EARLY TA_R(100.0)
/** No test is opened while either group's windows were out of band this often (ta_nis
 * out_rate): data that do not fit the model (an aided INS's wandering heading) leave the
 * calibration's sigmas unsupported, and the difference of two estimates over them would read as
 * a change (the aided preset: 3-4 of 10 drives before). A genuine change's own windows come
 * after its lock-out opened the test. */
#define TA_WATCH_MAX_OUT_RATE TA_R(0.3)

/** 1 if the consistency monitors support a test (both below TA_WATCH_MAX_OUT_RATE). O(1). */
int ta_watch_supported(const ta_nis nis[2]);

/** What the test compares: the misalignment (dtheta, dgamma, dpsi [rad]) and the lever arm [m]
 * with their sigmas, of the estimate now or of the calibration kept. */
typedef struct {
    ta_real angle[3], sigma[3], lever[3], sigma_lever[3];
} ta_watch_values;

/** What ta_watch_tick decided (bits). */
enum {
    TA_WATCH_FOUND = 1,    /**< the mounting changed: count it (the record is kept) */
    TA_WATCH_SETTLED = 2,  /**< the test is closed: a change re-converged, or none was found */
    TA_WATCH_SAME = 4      /**< closed without a change: fuse the kept calibration back in */
};

/** Open a test at t_us: the calibration e kept aside; quiet: opened by a new time line, whose
 * closing without a change counts no jump. O(1). */
void ta_watch_open(ta_change_watch *w, int64_t t_us, const ta_watch_values *e, int quiet);

/** One fusion of an open test (w->state != 0): e the estimate now, lever whether the lever arm is
 * estimated, settled whether every axis (and the lever arm) is below its converged sigma.
 * Returns TA_WATCH_* bits; 0 while the test goes on. O(1). */
int ta_watch_tick(ta_change_watch *w, int64_t t_us, const ta_watch_values *e, int lever, int settled);

/** Whether e's sigmas are all below conv_rad (misalignment) and, if lever, conv_m (lever arm). */
int ta_watch_settled(const ta_watch_values *e, ta_real conv_rad, int lever, ta_real conv_m);

/** The kept changes, most recent first, up to max. O(TA_CHANGES_KEPT). */
int ta_watch_changes(const ta_change_watch *w, ta_change *out, int max);

#endif
