/* The windowed NIS test of nis.h. */
#include "math/nis.h"

#include "math/numeric.h"

ta_real ta_nis_band(uint32_t n)
{
    const ta_real a = TA_R(2.0) / (TA_R(9.0) * (ta_real)n);
    const ta_real c = 1 - a + TA_R(3.72) * ta_sqrt(a);
    const ta_real b = c * c * c;
    return b > TA_NIS_FLOOR ? b : TA_NIS_FLOOR;
}

void ta_nis_reset(ta_nis *m)
{
    m->sum = 0;
    m->n = 0;
    m->gated = 0;
    m->t0_us = TA_NIS_NONE;
    m->mean = 0;
    m->gated_frac = 0;
    m->verdict = 0;
    m->out_rate = 0;
    m->white = 0;
    m->white_n = 0;
    ta_nis_chain_break(m);
}

void ta_nis_add(ta_nis *m, ta_real nu, ta_real s, int gated)
{
    const ta_real v = nu * nu / s;
    /* a NaN (no variance) is no evidence either way: the state's health says that */
    m->sum += v < TA_NIS_CLIP ? v : (v == v ? TA_NIS_CLIP : 0);
    m->n++;
    m->gated += gated ? 1u : 0u;
}

int ta_nis_tick(ta_nis *m, int64_t t_us, int64_t window_us)
{
    if (m->t0_us == TA_NIS_NONE || t_us < m->t0_us) {
        m->t0_us = t_us;   /* the first fusion, or a time line started again */
        return 0;
    }
    if (t_us - m->t0_us < window_us || m->n < TA_NIS_MIN_N) {
        return 0;
    }
    m->mean = m->sum / (ta_real)m->n;
    m->gated_frac = (ta_real)m->gated / (ta_real)m->n;
    m->verdict = (m->mean > ta_nis_band(m->n) ? TA_NIS_OUT : 0u) |
                 (m->gated_frac > TA_NIS_GATED_FRAC ? TA_NIS_GATED : 0u);
    m->out_rate += (((m->verdict & TA_NIS_OUT) ? TA_R(1) : TA_R(0)) - m->out_rate) * TA_R(0.1);
    m->sum = 0;
    m->n = 0;
    m->gated = 0;
    m->t0_us = t_us;
    return 1;
}

void ta_nis_chain_break(ta_nis *m)
{
    int i;
    m->chain = 0;
    for (i = 0; i < 3; ++i) {
        m->last[i] = 0;
        m->d1[i] = 0;
    }
}

/* One more sample v (a difference squared, over its variance factor) into the running mean. */
static void learn(ta_nis *m, ta_real v)
{
    if (!ta_finite(v)) {
        return;   /* no evidence: the inputs' checks and the state's health say the rest */
    }
    if (m->white_n < TA_NIS_WHITE_N) {
        m->white_n++;
    }
    m->white += (v - m->white) / (ta_real)m->white_n;
}

void ta_nis_diff1(ta_nis *m, const ta_real *r, int n)
{
    int i;
    for (i = 0; i < n; ++i) {
        if (m->chain > 0) {
            const ta_real d = r[i] - m->last[i];
            learn(m, TA_R(0.5) * d * d);
        }
        m->last[i] = r[i];
    }
    m->chain = 1;
}

void ta_nis_diff2(ta_nis *m, const ta_real *z, const ta_real *post, int n)
{
    int i;
    for (i = 0; i < n; ++i) {
        const ta_real d1 = z[i] - m->last[i];
        if (m->chain > 1) {
            const ta_real d2 = d1 - m->d1[i];
            learn(m, d2 * d2 / 6);
        }
        m->d1[i] = d1;
        m->last[i] = post[i];
    }
    m->chain = m->chain < 2 ? m->chain + 1 : 2;
}

ta_real ta_nis_noise(const ta_nis *m, ta_real r, ta_real learn_max)
{
    const ta_real hi = r * learn_max * learn_max;
    if (learn_max <= 1) {
        return r;
    }
    if (m->white_n < TA_NIS_WHITE_MIN) {
        return hi;   /* not learnt yet: the worst it may be, so that no early update counts
                        for hundreds of later ones */
    }
    return m->white > r ? (m->white < hi ? m->white : hi) : r;   /* a NaN: r */
}
