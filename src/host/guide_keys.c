/* The guide's keys (guide.*, twinalign/guide.h's ta_guide_config): a host's text only; a
 * firmware sets its ta_guide_config in code. */
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "config_file.h"

typedef struct {
    const char *name;
    size_t offset;
    double lo, hi;
    const char *help;
} guide_key;

#define G(field) offsetof(ta_guide_config, field)
static const guide_key KEYS[] = {
    {"guide.period_s", G(period_s), 1, 600, "a guidance cycle starts this often [s]"},
    {"guide.horizon_s", G(horizon_s), 2, 120, "each candidate manoeuvre's length [s]"},
    {"guide.step_s", G(step_s), 0.1, 10, "the prediction's step [s]"},
    {"guide.speed_mps", G(speed_mps), 0, 300, "manoeuvres are driven at least this fast [m/s]"},
    {"guide.turn_rate_dps", G(turn_rate_dps), 1e-3, 90, "a turn's yaw rate [deg/s]"},
    {"guide.max_accel_mps2", G(max_accel_mps2), 1e-3, 50,
     "the largest horizontal acceleration [m/s^2]"},
    {"guide.accel_mps2", G(accel_mps2), 1e-3, 50, "accelerating and braking [m/s^2]"},
    {"guide.hill_pitch_deg", G(hill_pitch_deg), 1e-3, 45, "a hill's pitch [deg]"},
    {"guide.roll_deg", G(roll_deg), 1e-3, 60, "a roll swing's amplitude [deg]"},
    {"guide.roll_period_s", G(roll_period_s), 1, 60, "a roll swing's period [s]"},
    {"guide.eta_max_s", G(eta_max_s), 60, 1e6, "predicted times beyond this read -1 [s]"},
};
#define N_KEYS (sizeof KEYS / sizeof KEYS[0])
static const char *const ASKABLE[] = {"turn", "accelerate", "climb", "roll"};

int ta_guide_key_known(const char *key)
{
    size_t i;
    for (i = 0; i < N_KEYS; ++i) {
        if (strcmp(key, KEYS[i].name) == 0) {
            return 1;
        }
    }
    return strcmp(key, "guide.manoeuvres") == 0;
}

static int set_manoeuvres(ta_guide_config *g, const char *value, char *err, size_t errlen)
{
    char buf[128], *save = NULL, *tok;
    uint32_t mask = 0;
    snprintf(buf, sizeof buf, "%s", value);
    for (tok = strtok_r(buf, ", ", &save); tok != NULL; tok = strtok_r(NULL, ", ", &save)) {
        size_t j;
        for (j = 0; j < 4 && strcmp(tok, ASKABLE[j]) != 0; ++j) {
        }
        if (j == 4) {
            snprintf(err, errlen, "guide.manoeuvres: expected a list of turn, accelerate, climb, "
                     "roll, got '%s'", tok);
            return -1;
        }
        mask |= 1u << (TA_MAN_TURN + j);
    }
    g->manoeuvres = mask;
    return 0;
}

int ta_guide_key_set(ta_guide_config *g, const char *key, const char *value, char *err,
                     size_t errlen)
{
    size_t i;
    char *end;
    double v;
    if (strcmp(key, "guide.manoeuvres") == 0) {
        return set_manoeuvres(g, value, err, errlen);
    }
    for (i = 0; i < N_KEYS && strcmp(key, KEYS[i].name) != 0; ++i) {
    }
    if (i == N_KEYS) {
        snprintf(err, errlen, "%s: unknown key", key);
        return -1;
    }
    v = strtod(value, &end);
    if (end == value || *end != '\0') {
        snprintf(err, errlen, "%s: expected a number, got '%s'", key, value);
        return -1;
    }
    if (!(v >= KEYS[i].lo && v <= KEYS[i].hi)) {
        snprintf(err, errlen, "%s: value %s out of range [%g, %g] (%s)", key, value, KEYS[i].lo,
                 KEYS[i].hi, KEYS[i].help);
        return -1;
    }
    *(ta_real *)(void *)((char *)g + KEYS[i].offset) = (ta_real)v;
    return 0;
}

const char *ta_guide_config_problem(const ta_guide_config *g)
{
    static ta_guide scratch;
    if (g->step_s > g->horizon_s / 2) {
        return "guide.step_s, guide.horizon_s: at least two steps to a manoeuvre";
    }
    return ta_guide_init(&scratch, g) == TA_OK ? NULL : "guide.*: out of range";
}

void ta_guide_keys_print(const ta_guide_config *g, void *stdio_file)
{
    FILE *fp = (FILE *)stdio_file;
    size_t i;
    int first = 1;
    for (i = 0; i < N_KEYS; ++i) {
        fprintf(fp, "%s = %.6g    # %s\n", KEYS[i].name,
                (double)*(const ta_real *)(const void *)((const char *)g + KEYS[i].offset),
                KEYS[i].help);
    }
    fprintf(fp, "guide.manoeuvres = ");
    for (i = 0; i < 4; ++i) {
        if (g->manoeuvres & (1u << (TA_MAN_TURN + i))) {
            fprintf(fp, "%s%s", first ? "" : ",", ASKABLE[i]);
            first = 0;
        }
    }
    fprintf(fp, "    # those the guidance may ask (drive always): turn, accelerate, climb, roll\n");
}
