/* The twinalign contract's epochs (dbc/twinalign.dbc): six frames per epoch with a counter,
 * in any order, assembled in slots and released in counter order once complete, or counted
 * incomplete after epoch_timeout_us. */
#include "bus/bus_internal.h"
#include "bus/can_codec.h"
#include "math/numeric.h"

static int older(uint8_t a, uint8_t b)
{
    return (int8_t)(uint8_t)(a - b) < 0;
}

/* Release complete epochs in counter order, each once no older epoch is still open. */
static void flush(ta_bus *b, int ins, int64_t now)
{
    ta_bus_slot *sl = b->ins[ins].slot;
    for (;;) {
        int i, w = -1;
        for (i = 0; i < TA_BUS_SLOTS; ++i) {
            if (sl[i].state == SLOT_WAITING && (w < 0 || older(sl[i].counter, sl[w].counter))) {
                w = i;
            }
        }
        if (w < 0) {
            return;
        }
        for (i = 0; i < TA_BUS_SLOTS; ++i) {
            if (sl[i].state == SLOT_OPEN && older(sl[i].counter, sl[w].counter)) {
                return;
            }
        }
        sl[w].state = SLOT_DONE;
        if (b->cfg.clock[ins] == TA_CLOCK_RECEIVE) { /* the epoch's first frame's receive time */
            sl[w].tag = (uint64_t)sl[w].first_rx_us & TAG_MASK;
        }
        ta_bus_deliver(b, ins, &sl[w], now);
    }
}

void ta_bus_expire(ta_bus *b, int64_t now)
{
    const int64_t timeout = (int64_t)b->cfg.epoch_timeout_us;
    int ins, i;
    if (!b->have_expiry || now <= b->expiry_us) {
        return; /* the common case: one comparison per frame */
    }
    b->have_expiry = 0;
    for (ins = 0; ins < 2; ++ins) {
        ta_bus_slot *sl = b->ins[ins].slot;
        int freed = 0;
        for (i = 0; i < TA_BUS_SLOTS; ++i) {
            if (sl[i].state != SLOT_OPEN && sl[i].state != SLOT_DONE) {
                continue;
            }
            if (now - sl[i].first_rx_us > timeout) {
                if (sl[i].state == SLOT_OPEN) {
                    ++b->count.incomplete;
                    freed = 1;
                }
                sl[i].state = SLOT_FREE;
            } else if (!b->have_expiry || sl[i].first_rx_us + timeout < b->expiry_us) {
                b->have_expiry = 1;
                b->expiry_us = sl[i].first_rx_us + timeout;
            }
        }
        if (freed) {
            flush(b, ins, now);
        }
    }
}

/* The slot of an epoch counter: its own, a free one, or the oldest one evicted. NULL for a
 * frame of an epoch already delivered. */
static ta_bus_slot *slot_for(ta_bus *b, int ins, uint8_t counter, int64_t now)
{
    ta_bus_slot *sl = b->ins[ins].slot;
    int i, pick = -1;
    for (i = 0; i < TA_BUS_SLOTS; ++i) {
        if (sl[i].state != SLOT_FREE && sl[i].counter == counter) {
            if (sl[i].state == SLOT_DONE) {
                ++b->count.duplicates;
                return NULL;
            }
            return &sl[i];
        }
    }
    for (i = 0; i < TA_BUS_SLOTS && pick < 0; ++i) {
        if (sl[i].state == SLOT_FREE) {
            pick = i;
        }
    }
    for (i = 0; i < TA_BUS_SLOTS && pick < 0; ++i) { /* forget the oldest delivered epoch */
        if (sl[i].state == SLOT_DONE) {
            int j;
            pick = i;
            for (j = i + 1; j < TA_BUS_SLOTS; ++j) {
                if (sl[j].state == SLOT_DONE && sl[j].first_rx_us < sl[pick].first_rx_us) {
                    pick = j;
                }
            }
        }
    }
    if (pick < 0) { /* all open or waiting: give up the oldest open epoch */
        for (i = 0; i < TA_BUS_SLOTS; ++i) {
            if (sl[i].state == SLOT_OPEN && (pick < 0 || older(sl[i].counter, sl[pick].counter))) {
                pick = i;
            }
        }
        TA_ASSERT(pick >= 0); /* every slot is open or waiting, and a waiting one needs an open
                                 older one: some slot is open */
        ++b->count.incomplete;
        sl[pick].state = SLOT_FREE;
        flush(b, ins, now);
    }
    sl[pick].state = SLOT_OPEN;
    sl[pick].counter = counter;
    sl[pick].have = 0;
    sl[pick].need = 0xFFu; /* unknown until the Time frame */
    sl[pick].flags = 0;
    sl[pick].first_rx_us = now;
    if (!b->have_expiry || now + (int64_t)b->cfg.epoch_timeout_us < b->expiry_us) {
        b->have_expiry = 1;
        b->expiry_us = now + (int64_t)b->cfg.epoch_timeout_us;
    }
    return &sl[pick];
}

void ta_bus_take_contract(ta_bus *b, int ins, int msg, const ta_can_frame *fr, int64_t now)
{
    ta_ins_part p;
    ta_bus_slot *sl;
    if (fr->len != 8 || (fr->flags & (TA_CAN_FD | TA_CAN_RTR))) {
        ++b->count.wrong_layout;
        return;
    }
    if (ta_codec_decode_ins(msg, fr->data, &p) != 0) {
        ++b->count.out_of_range;
        return;
    }
    sl = slot_for(b, ins, p.counter, now);
    if (sl == NULL) {
        return;
    }
    if (sl->have & (1u << msg)) {
        ++b->count.duplicates;
        return;
    }
    sl->have = (uint8_t)(sl->have | (1u << msg));
    switch (msg) {
    case TA_MSG_TIME:
        sl->tag = p.tag;
        sl->flags = p.flags;
        sl->need = (uint8_t)(NEED_CORE | ((p.flags & TA_VALID_POS) ? NEED_POS : 0u));
        break;
    case TA_MSG_ATTITUDE: sl->att[0] = p.v[0]; sl->att[1] = p.v[1]; break;
    case TA_MSG_ROLL_VEL_E: sl->att[2] = p.v[0]; sl->vel[0] = p.v[1]; break;
    case TA_MSG_VEL_NU: sl->vel[1] = p.v[0]; sl->vel[2] = p.v[1]; break;
    case TA_MSG_LAT_ALT: sl->lat = p.v[0]; sl->alt = p.v[1]; break;
    default: sl->lon = p.v[0]; break;
    }
    if (sl->state == SLOT_OPEN && (sl->have & sl->need) == sl->need) {
        sl->state = SLOT_WAITING;
        flush(b, ins, now);
    }
}
