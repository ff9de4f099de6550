/* What the transfer filter's files share (transfer.c, transfer_blob.c). Internal to the core. */
#ifndef TWINALIGN_TRANSFER_INTERNAL_H
#define TWINALIGN_TRANSFER_INTERNAL_H

#include "twinalign/transfer.h"

/** The biases decoupled from every other state at their prior variances, their means kept
 * (a restored calibration: transfer_blob.c). O(TA_TX_NX). */
void ta_tx_reopen_biases(ta_tx *f);

/** Whether every state, factor and estimate of the transfer filter is finite. O(n^2). */
int ta_tx_finite(const ta_tx *f);

#endif
