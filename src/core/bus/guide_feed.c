/* The guide on the bus (ta_bus_attach_guide): the only code of the bus layer that calls the
 * guide, reached through the plug the attach call sets, so that a firmware that never attaches
 * it does not link it. */
#include "bus/bus_internal.h"
#include "twinalign/guide.h"

static void step(ta_bus *b, const ta_epoch *e)
{
    (void)ta_guide_step(b->guide, &b->filter, e);
}

static void values(const ta_bus *b, uint32_t flags, uint32_t *next, int *valid, ta_real eta[3])
{
    ta_guidance o;
    int i;
    (void)ta_guide_get(b->guide, flags, &o);
    *next = o.next;
    *valid = o.cycles > 0;
    for (i = 0; i < 3; ++i) {
        eta[i] = o.eta_s[i];
    }
}

static const struct ta_bus_guide_plug_s plug = {step, values};

ta_status ta_bus_attach_guide(ta_bus *b, ta_guide *g, const ta_guide_config *cfg)
{
    if (b == NULL || g == NULL || cfg == NULL || b->cfg.profile[1] == TA_PROFILE_IMU ||
        ta_guide_init(g, cfg) != TA_OK) {
        return TA_ERR_ARG;
    }
    b->guide = g;
    b->guide_plug = &plug;
    return TA_OK;
}
