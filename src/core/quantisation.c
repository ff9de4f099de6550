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
 * epochs, g: the rounding decorrelates once the value has moved an LSB, which at a mean change
 * of nu LSB per epoch takes L = 1 / nu epochs; a run held longer than L (run > L epochs since
 * the value last moved) gets run^2 / L, so that a held value's epochs together count as about
 * two independent ones however long it is held, and not as thousands. Within a run of the
 * expected length the weights are equal: a rounded value's error goes from + LSB / 2 to
 * - LSB / 2 over its run, and equal weights leave that sawtooth's mean (zero), where weights
 * falling along the run would keep its first, one-signed part.
 */
#include "internal.h"
#include "rotation.h"

#define NU_GAIN TA_R(0.015625) /* 1/64: the mean change per epoch, over some 0.3 s at 200 Hz */
#define RUN_MAX 16384u         /* correlation length at most, epochs (82 s at 200 Hz) */
#define MOVED TA_R(1e-3)       /* a change of this many LSBs is a move (INS2 is interpolated) */

int ta_quantised(const ta_config *c)
{
    return c->att_lsb_arcsec[0] > 0 || c->att_lsb_arcsec[1] > 0 || c->vel_lsb_mps[0] > 0 ||
           c->vel_lsb_mps[1] > 0;
}

/* The variance of one value's rounding error at this epoch, in its unit squared. */
static ta_real one(ta_filter *f, int ins, int k, ta_real v, ta_real lsb, int wrap)
{
    ta_real l, g, nu = f->qz_nu[ins][k];
    uint32_t run = f->qz_run[ins][k];
    if (f->prev_ok) {
        ta_real d = v - f->qz_prev[ins][k];
        if (wrap) {
            d = ta_wrap_pi(d);
        }
        d = ta_fabs(d) / lsb;
        nu += NU_GAIN * ((d < 4 ? d : 4) - nu);  /* a jump of many LSBs is no faster motion */
        run = d > MOVED ? 1u : (run < RUN_MAX * 4u ? run + 1u : run);
    }
    f->qz_nu[ins][k] = nu;
    f->qz_run[ins][k] = run;
    f->qz_prev[ins][k] = v;
    l = nu * (ta_real)RUN_MAX > 1 ? 1 / nu : (ta_real)RUN_MAX;
    l = l < 1 ? 1 : l;
    g = (ta_real)run <= l ? l : (ta_real)run * (ta_real)run / l;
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
        const ta_real r = f->r_e[k < 2 ? 0 : 1];
        w[k] = r / (r + var[k]);
    }
}
