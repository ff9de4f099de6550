/* Pairing of INS2 with INS1 epochs by time tag, with the time shift (twinalign/pair.h). */
#include <string.h>

#include "filter/filter_internal.h"
#include "time/coarse.h"
#include "twinalign/pair.h"

#define SHIFT_MAX_US TA_SHIFT_MAX_US

ta_status ta_pair_init(ta_pair *p, uint32_t max_span_us)
{
    if (p == NULL || max_span_us == 0) {
        return TA_ERR_ARG;
    }
    memset(p, 0, sizeof *p);
    p->max_span_us = max_span_us;
    p->apply_us = TA_COARSE_APPLY_US;
    return TA_OK;
}

void ta_pair_reset(ta_pair *p)
{
    if (p == NULL) {
        return;
    }
    p->count.unpaired += (uint32_t)p->n;
    p->n = 0;
    p->h_n = 0;
    if (p->coarse.enabled) {
        ta_coarse_start(&p->coarse, p->vel_lsb, p->att_lsb);
    }
}

void ta_pair_flush(ta_pair *p)
{
    if (p != NULL) {
        p->count.unpaired += (uint32_t)p->n;
        p->n = 0;
    }
}

ta_status ta_pair_set_shift(ta_pair *p, int64_t shift_us)
{
    if (p == NULL || shift_us > SHIFT_MAX_US || shift_us < -SHIFT_MAX_US) {
        return TA_ERR_ARG;
    }
    p->shift_us = shift_us;
    return TA_OK;
}

ta_status ta_pair_time_config(ta_pair *p, const ta_config *cfg)
{
    ta_real ms;
    if (p == NULL || cfg == NULL || !ta_finite(cfg->time_offset_ms)) {
        return TA_ERR_ARG;
    }
    ms = cfg->time_offset_ms;
    ms = ms > 1000 ? 1000 : (ms < -1000 ? -1000 : ms);
    p->shift_us = ta_span_us(ms * 1000 + (ms >= 0 ? TA_R(0.5) : TA_R(-0.5)));
    p->apply_us = ta_quantised(cfg) ? TA_COARSE_APPLY_QUANTISED_US : TA_COARSE_APPLY_US;
    p->vel_lsb = cfg->vel_lsb_mps[0] > cfg->vel_lsb_mps[1] ? cfg->vel_lsb_mps[0] : cfg->vel_lsb_mps[1];
    p->att_lsb = (cfg->att_lsb_arcsec[0] > cfg->att_lsb_arcsec[1] ? cfg->att_lsb_arcsec[0]
                                                                 : cfg->att_lsb_arcsec[1]) *
                 TA_ARCSEC;
    ta_pair_coarse_enable(p, cfg->time_offset_sigma_ms > 0);
    return TA_OK;
}

int64_t ta_pair_shift(const ta_pair *p)
{
    return p == NULL ? 0 : p->shift_us;
}

void ta_pair_coarse_enable(ta_pair *p, int on)
{
    if (p == NULL) {
        return;
    }
    if (on) {
        ta_coarse_start(&p->coarse, p->vel_lsb, p->att_lsb);
    } else {
        memset(&p->coarse, 0, sizeof p->coarse);
    }
}

int ta_pair_coarse_state(const ta_pair *p)
{
    return p == NULL ? TA_COARSE_OFF : p->coarse.state;
}

int64_t ta_pair_coarse_offset(const ta_pair *p)
{
    return p == NULL || p->coarse.state != TA_COARSE_FOUND ? 0 : p->coarse.offset_us;
}

ta_status ta_pair_push(ta_pair *p, int ins, const ta_timed_sample *e)
{
    if (p == NULL || e == NULL || ins < 0 || ins > 1) {
        return TA_ERR_ARG;
    }
    if (ins == 0) {
        if (p->n == TA_PAIR_QUEUE) {
            p->head = (p->head + 1) % TA_PAIR_QUEUE;
            --p->n;
            ++p->count.unpaired;
        }
        p->queue[(p->head + p->n) % TA_PAIR_QUEUE] = *e;
        ++p->n;
    } else {
        if (p->h_n == TA_PAIR_HISTORY) {
            p->h_head = (p->h_head + 1) % TA_PAIR_HISTORY;
            --p->h_n;
        }
        p->hist[(p->h_head + p->h_n) % TA_PAIR_HISTORY] = *e;
        ++p->h_n;
    }
    if (p->coarse.state == TA_COARSE_SEARCHING &&
        ta_coarse_push(&p->coarse, ins, e) == TA_COARSE_FOUND) {
        const int64_t d = p->coarse.offset_us - p->shift_us;
        if (d > p->apply_us || d < -p->apply_us) {
            p->shift_us = p->coarse.offset_us;
        }
    }
    return TA_OK;
}

static int64_t abs64(int64_t v)
{
    return v < 0 ? -v : v;
}

/* INS2's i-th kept epoch (0 = oldest), its tag moved by the shift */
static int64_t hist_t(const ta_pair *p, int i)
{
    return p->hist[(p->h_head + i) % TA_PAIR_HISTORY].t_us - p->shift_us;
}

static const ta_ins_sample *hist_s(const ta_pair *p, int i)
{
    return &p->hist[(p->h_head + i) % TA_PAIR_HISTORY].s;
}

int ta_pair_next(ta_pair *p, ta_epoch *out)
{
    if (p == NULL || out == NULL) {
        return -1;
    }
    TA_ASSERT(p->n >= 0 && p->n <= TA_PAIR_QUEUE && p->h_n >= 0 && p->h_n <= TA_PAIR_HISTORY);
    while (p->n > 0 && p->h_n > 0) {
        const ta_timed_sample *e1 = &p->queue[p->head];
        const int64_t t = e1->t_us;
        int paired = 1, lo = 0, hi = p->h_n - 1;
        if (t > hist_t(p, hi) + 1) {
            return 0; /* INS2 has not passed it yet */
        }
        /* the newest INS2 epoch at or before t + 1 us (tags increase: a binary search) */
        if (hist_t(p, 0) > t + 1) {
            lo = -1;            /* older than everything kept: cannot be paired */
        } else {
            while (lo < hi) {
                const int mid = (lo + hi + 1) / 2;
                if (hist_t(p, mid) <= t + 1) {
                    lo = mid;
                } else {
                    hi = mid - 1;
                }
            }
        }
        if (lo >= 0 && abs64(t - hist_t(p, lo)) <= 1) {
            out->ins2 = *hist_s(p, lo);     /* (the next one is after t + 1 us: never exact) */
        } else if (lo >= 0 && lo + 1 < p->h_n &&
                   hist_t(p, lo + 1) - hist_t(p, lo) <= (int64_t)p->max_span_us) {
            const int64_t ta = hist_t(p, lo), tb = hist_t(p, lo + 1);
            const ta_real w = ta_us_real(t - ta) / ta_us_real(tb - ta);
            (void)ta_sample_interpolate(hist_s(p, lo), hist_s(p, lo + 1), w, &out->ins2);
            ++p->count.interpolated;
        } else {
            paired = 0;
        }
        p->head = (p->head + 1) % TA_PAIR_QUEUE;
        --p->n;
        if (paired) {
            ++p->count.paired;
            out->t_us = t;
            out->ins1 = e1->s;
            out->ins2_shift_us = p->shift_us;
            return 1;
        }
        ++p->count.unpaired;
    }
    return 0;
}

const ta_pair_counters *ta_pair_counts(const ta_pair *p)
{
    return p == NULL ? NULL : &p->count;
}

int ta_pair_waiting(const ta_pair *p)
{
    return p == NULL ? 0 : p->n;
}

int64_t ta_pair_waiting_t(const ta_pair *p, int i)
{
    if (p == NULL || i < 0 || i >= p->n) {
        return 0;
    }
    return p->queue[(p->head + i) % TA_PAIR_QUEUE].t_us;
}
