/* Pairing of INS2 with INS1 epochs by time tag (twinalign/pair.h). */
#include <string.h>

#include "internal.h"
#include "twinalign/pair.h"

ta_status ta_pair_init(ta_pair *p, uint32_t max_span_us)
{
    if (p == NULL || max_span_us == 0) {
        return TA_ERR_ARG;
    }
    memset(p, 0, sizeof *p);
    p->max_span_us = max_span_us;
    return TA_OK;
}

void ta_pair_reset(ta_pair *p)
{
    if (p == NULL) {
        return;
    }
    p->count.unpaired += (uint32_t)p->n;
    p->n = 0;
    p->n2 = 0;
}

void ta_pair_flush(ta_pair *p)
{
    if (p != NULL) {
        p->count.unpaired += (uint32_t)p->n;
        p->n = 0;
    }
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
        p->prev = p->last;
        p->last = *e;
        if (p->n2 < 2) {
            ++p->n2;
        }
    }
    return TA_OK;
}

static int64_t abs64(int64_t v)
{
    return v < 0 ? -v : v;
}

int ta_pair_next(ta_pair *p, ta_epoch *out)
{
    if (p == NULL || out == NULL) {
        return -1;
    }
    TA_ASSERT(p->n >= 0 && p->n <= TA_PAIR_QUEUE && p->n2 >= 0 && p->n2 <= 2);
    while (p->n > 0 && p->n2 > 0) {
        const ta_timed_sample *e1 = &p->queue[p->head];
        const ta_timed_sample *a = &p->prev, *b = &p->last;
        const int64_t t = e1->t_us;
        int paired = 1;
        if (t > b->t_us + 1) {
            return 0; /* INS2 has not passed it yet */
        }
        if (abs64(t - b->t_us) <= 1) {
            out->ins2 = b->s;
        } else if (p->n2 == 2 && abs64(t - a->t_us) <= 1) {
            out->ins2 = a->s;
        } else if (p->n2 == 2 && a->t_us < t && b->t_us - a->t_us <= (int64_t)p->max_span_us) {
            const ta_real w = (ta_real)(t - a->t_us) / (ta_real)(b->t_us - a->t_us);
            (void)ta_sample_interpolate(&a->s, &b->s, w, &out->ins2);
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
