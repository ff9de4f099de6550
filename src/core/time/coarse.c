/*
 * The coarse time-offset search of the pairing (twinalign/pair.h, "Time shift and coarse
 * search"): both streams' rotation rates and accelerations in bins of their own tags, the sum
 * of squared differences at every lag, a decision once the best lag stands out.
 */
#include <string.h>

#include "filter/filter_internal.h"
#include "time/coarse.h"
#include "twinalign/pair.h"

#define LAGS TA_COARSE_LAGS
#define RING TA_COARSE_RING
#define ACC_WEIGHT TA_R(0.05)       /* s: 1 m/s^2 counts as 0.05 rad/s */
#define VEL_REF TA_R(1e-3)          /* m/s: velocities rounded coarser are left out */
#define NOISE_MARGIN TA_R(0.5)      /* rounded data: the mean difference against noise_floor */
#define MAX_STEP_US 100000          /* no rate across a longer silence */
#define MIN_CENTERS 250u            /* 5 s of bins before any decision */
#define DECIDE_EVERY 25u            /* bins between decisions (0.5 s) */

void ta_coarse_start(ta_coarse *c, ta_real vel_lsb, ta_real att_lsb)
{
    int i, k;
    memset(c, 0, sizeof *c);
    /* A rounded velocity's rate is a train of spikes (one LSB in one step: 3 m/s^2 at 1/64
     * m/s), periodic on a steady acceleration, and two INSs whose velocities differ by a few
     * mm/s round at times apart by that over the acceleration. Weighed as motion, the trains
     * made the search find -115 ms for 0 at the start of an Xsens drive: rounded velocities
     * are left out, the rotation decides. */
    c->acc_weight = vel_lsb > VEL_REF ? 0 : ACC_WEIGHT;
    /* One rounding step of the attitude in a bin: its squared rate. Sparse steps can line up
     * at any lag, so rounded data decide only once the mean squared difference over the lags
     * is NOISE_MARGIN of it: on the paper drive through SBG and Xsens frames rounding alone
     * stayed at 0.001-0.13 of it (and would have decided -130 ms for 0), its first turn
     * reached 0.7-1.7. */
    c->bin_us = TA_COARSE_BIN_US;
    c->noise_floor = att_lsb * att_lsb / (TA_R(1e-12) * ta_us_real(c->bin_us) * ta_us_real(c->bin_us));
    c->enabled = 1;
    c->state = TA_COARSE_SEARCHING;
    for (k = 0; k < 2; ++k) {
        for (i = 0; i < RING; ++i) {
            c->s[k].stamp[i] = -1;
        }
    }
}

void ta_coarse_start_bins(ta_coarse *c, int64_t bin_us)
{
    ta_coarse_start(c, 0, 0);
    c->bin_us = bin_us;
}

static int slot(int64_t bin)
{
    uint32_t m;
    (void)ta_div_floor(bin, RING, &m);
    return (int)m;
}

/* The bin being filled is complete: into the ring. */
static void close_bin(ta_coarse_stream *s)
{
    int i;
    if (s->n > 0) {
        const int k = slot(s->bin);
        for (i = 0; i < TA_COARSE_CH; ++i) {
            s->ring[k][i] = s->sum[i] / (ta_real)s->n;
        }
        s->stamp[k] = s->bin;
    }
    s->done = s->bin;
    memset(s->sum, 0, sizeof s->sum);
    s->n = 0;
}

/* INS2's bin `center` against INS1's at every lag. */
static void compare(ta_coarse *c, int64_t center)
{
    const ta_coarse_stream *s1 = &c->s[0], *s2 = &c->s[1];
    const int k2 = slot(center);
    int lag, i;
    if (s2->stamp[k2] != center) {
        return;                     /* INS2 had no epoch in that bin */
    }
    for (lag = -LAGS; lag <= LAGS; ++lag) {
        const int64_t b1 = center - lag;
        const int k1 = slot(b1);
        ta_real d = 0;
        if (s1->stamp[k1] != b1) {
            continue;
        }
        for (i = 0; i < TA_COARSE_CH; ++i) {
            const ta_real e = s2->ring[k2][i] - s1->ring[k1][i];
            d += e * e;
        }
        c->ssd[lag + LAGS] += d;
        c->cnt[lag + LAGS]++;
    }
    c->centers++;
}

/* Decide if the best lag is unambiguous; returns its index or -1. */
static int best_lag(const ta_coarse *c, ta_real m[RING])
{
    ta_real mean = 0, second = 0;
    int i, best = -1, n = 0, have_second = 0;
    for (i = 0; i < RING; ++i) {
        if (c->cnt[i] < c->centers / 2 || c->cnt[i] == 0) {
            return -1;              /* every lag needs most of the bins */
        }
        m[i] = c->ssd[i] / (ta_real)c->cnt[i];
        mean += m[i];
        ++n;
        if (best < 0 || m[i] < m[best]) {
            best = i;
        }
    }
    mean /= (ta_real)n;
    if (best <= 0 || best >= RING - 1 || !(m[best] < mean / 20) ||
        !(mean >= NOISE_MARGIN * c->noise_floor)) {
        return -1;                  /* at the edge, no clear dip, or too little motion */
    }
    for (i = 0; i < RING; ++i) {
        if ((i < best - 2 || i > best + 2) && (!have_second || m[i] < second)) {
            second = m[i];
            have_second = 1;
        }
    }
    return have_second && second >= 2 * m[best] ? best : -1;
}

/* One sample of stream ins's channels, of time t_us, into its bin. */
static void bin_sample(ta_coarse *c, int ins, int64_t t_us, const ta_real ch[TA_COARSE_CH])
{
    ta_coarse_stream *s = &c->s[ins];
    const int64_t bin = ta_div_floor(t_us, (uint32_t)c->bin_us, NULL);
    int i;
    if (!s->have_bin) {
        s->have_bin = 1;
        s->bin = bin;
        s->done = bin - 1;
    } else if (bin > s->bin) {
        close_bin(s);
        s->bin = bin;
    }
    if (bin == s->bin) {
        for (i = 0; i < TA_COARSE_CH; ++i) {
            s->sum[i] += ch[i];
        }
        s->n++;
    }
}

static int advance(ta_coarse *c);

int ta_coarse_push(ta_coarse *c, int ins, const ta_timed_sample *e)
{
    ta_coarse_stream *s = &c->s[ins];
    ta_mat3 cm;
    int i, k;
    if (c->state != TA_COARSE_SEARCHING) {
        return c->state;
    }
    ta_attitude_dcm(&e->s, &cm);
    if (s->have && e->t_us > s->t_us && e->t_us - s->t_us <= MAX_STEP_US) {
        const ta_real h = ta_us_real(e->t_us - s->t_us) * TA_R(1e-6), inv = 1 / h;
        ta_real d[3][3], ch[TA_COARSE_CH];
        for (i = 0; i < 3; ++i) {
            for (k = 0; k < 3; ++k) {
                d[i][k] = cm.m[i][0] * s->c[k][0] + cm.m[i][1] * s->c[k][1] + cm.m[i][2] * s->c[k][2];
            }
            ch[3 + i] = c->acc_weight * (e->s.vel[i] - s->v[i]) * inv;
        }
        ch[0] = (d[2][1] - d[1][2]) * TA_R(0.5) * inv;   /* w_nb^n from C C_prev^T */
        ch[1] = (d[0][2] - d[2][0]) * TA_R(0.5) * inv;
        ch[2] = (d[1][0] - d[0][1]) * TA_R(0.5) * inv;
        bin_sample(c, ins, s->t_us + (e->t_us - s->t_us) / 2, ch);
    }
    s->have = 1;
    s->t_us = e->t_us;
    memcpy(s->c, cm.m, sizeof s->c);
    memcpy(s->v, e->s.vel, sizeof s->v);
    return advance(c);
}

int ta_coarse_add(ta_coarse *c, int ins, int64_t t_us, const ta_real ch[TA_COARSE_CH])
{
    if (c->state != TA_COARSE_SEARCHING) {
        return c->state;
    }
    bin_sample(c, ins, t_us, ch);
    return advance(c);
}

/* Compare what both streams' closed bins allow; decide every DECIDE_EVERY of them. */
static int advance(ta_coarse *c)
{
    if (!c->s[0].have_bin || !c->s[1].have_bin) {
        return c->state;
    }
    if (!c->have_center) {
        c->have_center = 1;
        c->center = (c->s[0].done > c->s[1].done ? c->s[0].done : c->s[1].done) + LAGS;
    }
    {
        /* after a silence or a clock jump skip what can no longer be compared (bounded work) */
        const int64_t a = c->s[1].done, b = c->s[0].done - LAGS, lim = a < b ? a : b;
        if (lim - c->center > RING) {
            c->center = lim - RING;
        }
    }
    /* INS2's bin `center` is compared once INS1's bins reach center + LAGS */
    while (c->center <= c->s[1].done && c->center + LAGS <= c->s[0].done) {
        compare(c, c->center);
        c->center++;
        if (c->centers >= MIN_CENTERS && c->centers % DECIDE_EVERY == 0) {
            ta_real *m = c->mean;              /* scratch in the state: a small stack */
            const int b = best_lag(c, m);
            if (b >= 0) {
                const ta_real den = m[b - 1] - 2 * m[b] + m[b + 1];
                ta_real frac = den > 0 ? TA_R(0.5) * (m[b - 1] - m[b + 1]) / den : 0;
                frac = frac > TA_R(0.5) ? TA_R(0.5) : (frac < TA_R(-0.5) ? TA_R(-0.5) : frac);
                c->offset_us = ta_span_us(((ta_real)(b - LAGS) + frac) * ta_us_real(c->bin_us));
                c->state = TA_COARSE_FOUND;
                return c->state;
            }
        }
    }
    return c->state;
}
