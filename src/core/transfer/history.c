/* The slave's recent states (attitude, velocity, rates), for fusing a late master's record at
 * the slave's time of it: a ring of TA_TX_HIST points at most every 5 ms. */
#include "math/numeric.h"
#include "math/rotation.h"
#include "transfer/transfer_internal.h"

static const ta_tx_point *hist_at(const ta_tx *f, uint32_t back)
{
    return &f->hist[(f->hist_head + TA_TX_HIST - back) % TA_TX_HIST];
}

/* The slot for a new point at time t: the newest entry again while it is within
 * hist_every_us of the one before it (the spacing kept), a new one otherwise. */
ta_tx_point *ta_tx_hist_slot(ta_tx *f, int64_t t)
{
    if (!(f->hist_n > 1 && f->hist_every_us > 0 && t - hist_at(f, 1)->t_us < f->hist_every_us)) {
        f->hist_head = (f->hist_head + 1) % TA_TX_HIST;
        if (f->hist_n < TA_TX_HIST) {
            f->hist_n++;
        }
    }
    return &f->hist[f->hist_head];
}

void ta_tx_hist_push(ta_tx *f, const ta_tx_point *p)
{
    *ta_tx_hist_slot(f, p->t_us) = *p;
}

/* The slave at time t from the history (linear in v and the rates, normalised linear in q).
 * Returns 0, or -1 if t is before the oldest entry or after the newest. */
int ta_tx_hist_interp(const ta_tx *f, int64_t t, ta_tx_point *out)
{
    uint32_t b;
    if (f->hist_n == 0 || t > hist_at(f, 0)->t_us) {
        return -1;
    }
    for (b = 0; b + 1 < f->hist_n; ++b) {
        const ta_tx_point *hi = hist_at(f, b), *lo = hist_at(f, b + 1);
        if (t >= lo->t_us) {
            const ta_real u = ta_us_real(t - lo->t_us) / ta_us_real(hi->t_us - lo->t_us);
            ta_real dot = 0, s;
            int i;
            for (i = 0; i < 4; ++i) {
                dot += lo->q[i] * hi->q[i];
            }
            s = dot < 0 ? -1 : 1;
            for (i = 0; i < 4; ++i) {
                out->q[i] = (1 - u) * lo->q[i] + u * s * hi->q[i];
            }
            ta_quat_normalise(out->q);
            for (i = 0; i < 3; ++i) {
                out->v[i] = (1 - u) * lo->v[i] + u * hi->v[i];
                out->w_n[i] = (1 - u) * lo->w_n[i] + u * hi->w_n[i];
                out->a_n[i] = (1 - u) * lo->a_n[i] + u * hi->a_n[i];
                out->f_n[i] = (1 - u) * lo->f_n[i] + u * hi->f_n[i];
                out->w_raw[i] = (1 - u) * lo->w_raw[i] + u * hi->w_raw[i];
            }
            out->t_us = t;
            return 0;
        }
    }
    if (t == hist_at(f, 0)->t_us) {
        *out = *hist_at(f, 0);
        return 0;
    }
    return -1;
}
