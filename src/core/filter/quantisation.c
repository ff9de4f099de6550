/*
 * Measurement weights for quantised INS outputs (docs/filter.md, "Quantised outputs").
 *
 * A vendor frame rounds attitude and velocity to a coarse LSB (SBG: 1e-4 rad, 0.01 m/s). On
 * smooth motion the rounding error is not white: it stays put while the value sits within one
 * LSB, and a straight segment then carries one error for its whole length. Taken as white, the
 * filter averages it over thousands of epochs and is sure of a value some arcseconds off (the
 * paper drive through SBG frames: 2.9 +- 0.11, 3.5 +- 0.11, -9.2 +- 0.92 arcsec, "converged").
 *
 * Each quantised value's error is given the variance LSB^2 / 12 times a correlation length in
 * epochs, g. The rounding error is set by where the true value sits within its LSB, its phase;
 * it decorrelates as the phase walks. At a rate of nu LSB per epoch the phase moves by f, the
 * distance of nu to the nearest whole number, each epoch, so L = 1 / f: 1 / nu for slow
 * motion, and long again near a whole number of LSBs per epoch (a pitch ramp of one or two
 * LSBs per epoch keeps one error for long: taken as decorrelating, it made an OxTS drive's
 * dtheta 3.5 +- 0.43 arcsec). f is read off the rounded changes themselves: they are the two
 * whole numbers around nu, the upper one with probability frac(nu), so their variance is
 * v = f (1 - f), f = (1 - sqrt(1 - 4 v)) / 2; both the mean and the variance are running
 * means over some 64 epochs. A rate's lag would put f where the rate was; the changes' own
 * spread says where the phase walks now.
 *
 * A rate that is constant walks the phase periodically: at m / n LSB per epoch the phase takes
 * only n values, again and again, and a constant-rate stretch of any length averages n
 * rounding errors, not its length over L (the paper drive's pitch ramps at 100 Hz through OxTS
 * frames: 1.25 LSB per epoch for 3 s, four phases, a 7 arcsec mean error in dtheta). So the
 * rounded changes of the last PERIODS epochs are kept, and R_m counts the epochs for which the
 * change equals the one m epochs before (m = 1: a held value or a whole number of LSBs per
 * epoch). A pattern repeated beyond L m epochs gets g = R_m^2 / (m L): its epochs together
 * count as about 1.6 m independent ones however long it lasts. Periods longer than PERIODS
 * epochs are not seen; their phases are more, and the mean error of a periodic stretch is at
 * most LSB / (2 n).
 *
 * Within a pattern of the expected length the weights are equal: a rounded value's error goes
 * from + LSB / 2 to - LSB / 2 over a run, and equal weights leave that sawtooth's mean (zero),
 * where weights falling along the run would keep its first, one-signed part.
 */
#include "filter/filter_internal.h"
#include "math/rotation.h"

#define NU_GAIN TA_R(0.015625) /* 1/64: the mean change per epoch, over some 0.3 s at 200 Hz */
#define RUN_MAX 16384u         /* correlation length at most, epochs (82 s at 200 Hz) */
#define PERIODS TA_QZ_PERIODS  /* repeated patterns of changes looked for, up to this period */

int ta_quantised(const ta_config *c)
{
    return c->att_lsb_arcsec[0] > 0 || c->att_lsb_arcsec[1] > 0 || c->vel_lsb_mps[0] > 0 ||
           c->vel_lsb_mps[1] > 0;
}

/* The variance of one value's rounding error at this epoch, in its unit squared. */
static ta_real one(ta_filter *f, int ins, int k, ta_real v, ta_real lsb, int wrap)
{
    ta_real l, g, nu = f->qz_nu[ins][k], var = f->qz_var[ins][k];
    int16_t *hist = f->qz_hist[ins][k];
    uint16_t *runs = f->qz_runs[ins][k];
    int m;
    if (f->prev_ok) {
        ta_real d = v - f->qz_prev[ins][k], dq;
        int16_t c;
        if (wrap) {
            d = ta_wrap_pi(d);
        }
        d /= lsb;
        d = d > 8 ? 8 : (d < -8 ? -8 : d);       /* a jump of many LSBs is no faster motion */
        nu += NU_GAIN * (d - nu);
        var += NU_GAIN * ((d - nu) * (d - nu) - var);
        dq = d * 256;                             /* 1/256 LSB: INS2 may be interpolated */
        c = (int16_t)(dq >= 0 ? dq + TA_R(0.5) : dq - TA_R(0.5));
        for (m = PERIODS; m >= 1; --m) {          /* hist[m - 1]: the change m epochs back */
            const int same = hist[m - 1] - c <= 2 && c - hist[m - 1] <= 2;
            runs[m - 1] = same ? (uint16_t)(runs[m - 1] < 0xFFFFu ? runs[m - 1] + 1u : runs[m - 1])
                               : 0u;
        }
        for (m = PERIODS - 1; m >= 1; --m) {
            hist[m] = hist[m - 1];
        }
        hist[0] = c;
    }
    f->qz_nu[ins][k] = nu;
    f->qz_var[ins][k] = var;
    f->qz_prev[ins][k] = v;
    {   /* walk <= 1/2: l >= 2 */
        const ta_real walk = var < TA_R(0.25) ? (1 - ta_sqrt(1 - 4 * var)) / 2 : TA_R(0.5);
        l = walk * (ta_real)RUN_MAX > 1 ? 1 / walk : (ta_real)RUN_MAX;
    }
    g = l;
    for (m = 1; m <= PERIODS; ++m) {
        const ta_real r = (ta_real)runs[m - 1], lm = l * (ta_real)m;
        if (r > lm && r * r / lm > g) {
            g = r * r / lm;
        }
    }
    return lsb * lsb * (TA_R(1.0) / 12) * g;
}

void ta_quantisation_weights(ta_filter *f, const ta_epoch *e, ta_real w[5])
{
    const ta_config *c = &f->cfg;
    ta_real var[5] = {0, 0, 0, 0, 0};
    int ins, k;
    for (ins = 0; ins < 2; ++ins) {
        const ta_ins_sample *s = ins == 0 ? &e->ins1 : &e->ins2;
        const ta_real a = c->att_lsb_arcsec[ins] * TA_ARCSEC, v = c->vel_lsb_mps[ins];
        if (a > 0) {  /* the attitude rows are Euler increments (theta, gamma, psi) */
            var[2] += one(f, ins, 0, s->pitch, a, 0);
            var[3] += one(f, ins, 1, s->roll, a, 1);
            var[4] += one(f, ins, 2, s->heading, a, 1);
        }
        if (v > 0) {
            var[0] += one(f, ins, 3, s->vel[0], v, 0);
            var[1] += one(f, ins, 4, s->vel[1], v, 0);
        }
    }
    for (k = 0; k < 5; ++k) {
        const ta_real r = ta_noise_in_use(f, k < 2 ? 0 : 1);
        w[k] = r / (r + var[k]);
    }
}
