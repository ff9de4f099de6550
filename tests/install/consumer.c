/* Uses the installed core: every key has its default, a filter starts, one epoch steps, the
 * bus layer takes a frame. Prints "ok <scalar size> <keys>" and exits 0. */
#include <stdio.h>
#include <string.h>

#include "twinalign/bus.h"
#include "twinalign/keys.h"
#include "twinalign/twinalign.h"

static ta_bus bus;

int main(void)
{
    ta_config cfg;
    ta_bus_config bc;
    ta_epoch e;
    ta_can_frame fr, out[TA_BUS_MAX_OUT];
    size_t n;
    ta_keys(&n);
    ta_config_default(&cfg);
    ta_bus_config_default(&bc);
    if (ta_config_problem(&cfg) != NULL || ta_bus_init(&bus, &bc, &cfg) != TA_OK) {
        return 1;
    }
    memset(&e, 0, sizeof e);
    e.t_us = 1000;
    e.ins1.lat = e.ins2.lat = TA_R(0.7);
    if (ta_step(&bus.filter, &e) != TA_OK || !ta_initialised(&bus.filter)) {
        return 1;
    }
    memset(&fr, 0, sizeof fr);
    fr.id = 0x7FF;
    fr.len = 8;
    if (ta_bus_on_frame(&bus, &fr, 0, out) < 0 || bus.count.foreign != 1) {
        return 1;
    }
    printf("ok %u %u\n", (unsigned)sizeof(ta_real), (unsigned)n);
    return 0;
}
