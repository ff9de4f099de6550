#include "config_file.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    const char *name;
    size_t offset;     /* of the ta_real (or the first of a per-INS pair) */
    int per_ins;
    const char *help;
} key_def;

#define K(field, per, help) {#field, offsetof(ta_config, field), per, help}
static const key_def KEYS[] = {
    K(rate_hz, 0, "nominal epoch rate [Hz]"),
    K(max_gap_s, 0, "longer steps are gaps [s]"),
    K(gyro_bias_dph, 1, "gyro constant drift, 1 sigma [deg/h]"),
    K(gyro_arw_dpsh, 1, "gyro angle random walk [deg/sqrt(h)]"),
    K(gyro_bias_rw_dph_sqrth, 0, "relative drift random walk [deg/h/sqrt(h)]"),
    K(accel_bias_ug, 1, "accelerometer constant bias, 1 sigma [ug]"),
    K(accel_vrw_ugpshz, 1, "accelerometer velocity random walk [ug/sqrt(Hz)]"),
    K(accel_bias_rw_ug_sqrts, 0, "relative bias random walk [ug/sqrt(s)]"),
    K(vel_noise_mps, 0, "velocity-difference noise [m/s]"),
    K(att_noise_arcsec, 0, "attitude-difference noise [arcsec]"),
    K(init_vel_sigma_mps, 0, "initial velocity-difference sigma [m/s]"),
    K(init_att_sigma_arcsec, 0, "initial platform-angle sigma [arcsec]"),
    K(init_mis_sigma_deg, 0, "initial misalignment sigma [deg]"),
    K(converged_sigma_arcsec, 0, "converged below this sigma [arcsec]"),
    K(gate_sigma, 0, "innovation gate [sigmas], 0 = off"),
    K(reset_after_s, 0, "re-open INS error states after this long gated [s]"),
    K(max_speed_mps, 0, "input validation: largest velocity component [m/s]"),
};
#undef K
#define NKEYS (sizeof KEYS / sizeof KEYS[0])

static const key_def *find(const char *key, int *ins)
{
    size_t i;
    *ins = -1;
    if (strncmp(key, "ins1.", 5) == 0 || strncmp(key, "ins2.", 5) == 0) {
        *ins = key[3] - '1';
        key += 5;
    }
    for (i = 0; i < NKEYS; ++i) {
        if (strcmp(KEYS[i].name, key) == 0) {
            if (*ins >= 0 && !KEYS[i].per_ins) {
                return NULL;
            }
            return &KEYS[i];
        }
    }
    return NULL;
}

int ta_config_has_key(const char *key)
{
    int ins;
    return strcmp(key, "model") == 0 || strcmp(key, "fuse_every") == 0 || find(key, &ins) != NULL;
}

int ta_config_equal(const ta_config *a, const ta_config *b)
{
    size_t i;
    if (a->model != b->model || a->fuse_every != b->fuse_every) {
        return 0;
    }
    for (i = 0; i < NKEYS; ++i) {
        const ta_real *x = (const ta_real *)(const void *)((const char *)a + KEYS[i].offset);
        const ta_real *y = (const ta_real *)(const void *)((const char *)b + KEYS[i].offset);
        if (x[0] != y[0] || (KEYS[i].per_ins && x[1] != y[1])) {
            return 0;
        }
    }
    return 1;
}

int ta_config_set(ta_config *cfg, const char *key, const char *value, char *err, size_t errlen)
{
    const key_def *k;
    int ins;
    double v;
    char *end;
    ta_real *field;
    ta_config trial = *cfg;
    if (strcmp(key, "model") == 0) {
        if (strcmp(value, "dcm") == 0) {
            cfg->model = TA_MODEL_DCM;
        } else if (strcmp(value, "paper") == 0) {
            cfg->model = TA_MODEL_PAPER;
        } else {
            snprintf(err, errlen, "model: expected dcm or paper, got '%s'", value);
            return -1;
        }
        return 0;
    }
    if (strcmp(key, "fuse_every") == 0) {
        long n;
        errno = 0;
        n = strtol(value, &end, 10);
        if (end == value || *end != '\0' || errno != 0 || n < 1 || n > 16) {
            snprintf(err, errlen, "fuse_every: expected a whole number 1..16, got '%s'", value);
            return -1;
        }
        cfg->fuse_every = (uint32_t)n;
        return 0;
    }
    k = find(key, &ins);
    if (k == NULL) {
        snprintf(err, errlen, "%s: unknown key", key);
        return -1;
    }
    errno = 0;
    v = strtod(value, &end);
    if (end == value || *end != '\0' || errno == ERANGE || !isfinite(v)) {
        snprintf(err, errlen, "%s: expected a number, got '%s'", key, value);
        return -1;
    }
    field = (ta_real *)(void *)((char *)&trial + k->offset);
    if (k->per_ins && ins < 0) {
        field[0] = field[1] = (ta_real)v;
    } else {
        field[ins > 0 ? 1 : 0] = (ta_real)v;
    }
    {
        ta_filter probe;
        if (ta_init(&probe, &trial) != TA_OK) {
            snprintf(err, errlen, "%s: value %s out of range (%s)", key, value, k->help);
            return -1;
        }
    }
    *cfg = trial;
    return 0;
}


typedef struct {
    const char *name;
    int kind; /* 0 id, 1 flag, 2 milliseconds, 3 rate [Hz] */
    const char *help;
} bus_key;

static const bus_key BUS_KEYS[] = {
    {"ins1_base", 0, "first ID of INS1's six messages"},
    {"ins2_base", 0, "first ID of INS2's six messages"},
    {"out_base", 0, "first ID of the six output messages"},
    {"extended", 1, "1: 29-bit IDs, 0: 11-bit"},
    {"epoch_timeout_ms", 2, "incomplete epochs dropped after [ms]"},
    {"stream_timeout_ms", 2, "a stream silent this long is not alive [ms]"},
    {"pos_max_age_ms", 2, "position advanced by velocity at most this long [ms]"},
    {"pair_max_span_ms", 2, "INS2 interpolated over at most this [ms]"},
    {"out_rate_hz", 3, "estimate output rate [Hz], 0 = none"},
    {"status_rate_hz", 3, "status output rate [Hz], 0 = none"},
};
#define NBUS (sizeof BUS_KEYS / sizeof BUS_KEYS[0])

static uint32_t *bus_field(ta_bus_config *c, size_t i)
{
    uint32_t *const f[] = {&c->ins_base[0], &c->ins_base[1], &c->out_base, NULL,
                           &c->epoch_timeout_us, &c->stream_timeout_us, &c->pos_max_age_us,
                           &c->pair_max_span_us, &c->out_period_us, &c->status_period_us};
    return f[i];
}

int ta_bus_config_set(ta_bus_config *cfg, const char *key, const char *value, char *err,
                      size_t errlen)
{
    static ta_bus probe; /* ta_bus_init's checks, on a scratch instance (host: not reentrant) */
    ta_bus_config trial = *cfg;
    ta_config fc;
    size_t i;
    char *end;
    for (i = 0; i < NBUS && strcmp(BUS_KEYS[i].name, key) != 0; ++i) {
    }
    if (i == NBUS) {
        snprintf(err, errlen, "bus.%s: unknown key", key);
        return -1;
    }
    errno = 0;
    if (BUS_KEYS[i].kind <= 1) {
        const unsigned long v = strtoul(value, &end, 0);
        if (end == value || *end != '\0' || errno != 0 || value[0] == '-' ||
            v > (BUS_KEYS[i].kind == 1 ? 1ul : 0x1FFFFFFFul)) {
            snprintf(err, errlen, "bus.%s: expected %s, got '%s'", key,
                     BUS_KEYS[i].kind == 1 ? "0 or 1" : "a CAN ID (0x... allowed)", value);
            return -1;
        }
        if (BUS_KEYS[i].kind == 1) {
            trial.extended = (int)v;
        } else {
            *bus_field(&trial, i) = (uint32_t)v;
        }
    } else {
        const double v = strtod(value, &end);
        double us;
        if (end == value || *end != '\0' || errno != 0 || !(v >= 0) || v > 1e6) {
            snprintf(err, errlen, "bus.%s: expected a number >= 0, got '%s'", key, value);
            return -1;
        }
        us = BUS_KEYS[i].kind == 2 ? v * 1e3 : (v > 0 ? 1e6 / v : 0);
        if (us > 4e9 || (v > 0 && us < 1)) {
            snprintf(err, errlen, "bus.%s: value %s out of range", key, value);
            return -1;
        }
        *bus_field(&trial, i) = (uint32_t)llround(us);
    }
    ta_config_default(&fc);
    if (ta_bus_init(&probe, &trial, &fc) != TA_OK) {
        snprintf(err, errlen, "bus.%s: value %s refused (%s): IDs overlapping or beyond %s bits, "
                 "or a zero timeout", key, value, BUS_KEYS[i].help, trial.extended ? "29" : "11");
        return -1;
    }
    *cfg = trial;
    return 0;
}

void ta_settings_default(ta_settings *s)
{
    ta_config_default(&s->filter);
    ta_bus_config_default(&s->bus);
}

int ta_settings_set(ta_settings *s, const char *key, const char *value, char *err, size_t errlen)
{
    if (strncmp(key, "bus.", 4) == 0) {
        return ta_bus_config_set(&s->bus, key + 4, value, err, errlen);
    }
    return ta_config_set(&s->filter, key, value, err, errlen);
}

int ta_settings_load(ta_settings *s, const char *path, ta_settings_extra extra, void *user,
                     char *err, size_t errlen)
{
    FILE *fp = fopen(path, "r");
    char line[512], msg[256];
    long n = 0;
    if (fp == NULL) {
        snprintf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
        return -1;
    }
    while (fgets(line, sizeof line, fp) != NULL) {
        char *p = line, *eq, *key, *val, *e;
        ++n;
        if ((e = strchr(p, '#')) != NULL) {
            *e = '\0';
        }
        while (*p == ' ' || *p == '\t') {
            ++p;
        }
        e = p + strlen(p);
        while (e > p && (e[-1] == '\n' || e[-1] == '\r' || e[-1] == ' ' || e[-1] == '\t')) {
            *--e = '\0';
        }
        if (*p == '\0') {
            continue;
        }
        eq = strchr(p, '=');
        if (eq == NULL) {
            snprintf(err, errlen, "%s:%ld: expected 'key = value'", path, n);
            fclose(fp);
            return -1;
        }
        *eq = '\0';
        key = p;
        val = eq + 1;
        e = eq;
        while (e > key && (e[-1] == ' ' || e[-1] == '\t')) {
            *--e = '\0';
        }
        while (*val == ' ' || *val == '\t') {
            ++val;
        }
        if (extra != NULL && strncmp(key, "bus.", 4) != 0 && !ta_config_has_key(key)) {
            const int rc = extra(user, key, val, msg, sizeof msg);
            if (rc == 0) {
                continue;
            }
            if (rc < 0) {
                snprintf(err, errlen, "%s:%ld: %s", path, n, msg);
                fclose(fp);
                return -1;
            }
        }
        if (ta_settings_set(s, key, val, msg, sizeof msg) != 0) {
            snprintf(err, errlen, "%s:%ld: %s", path, n, msg);
            fclose(fp);
            return -1;
        }
    }
    fclose(fp);
    return 0;
}

void ta_settings_print(const ta_settings *s, void *stdio_file)
{
    FILE *fp = (FILE *)stdio_file;
    const ta_config *cfg = &s->filter;
    ta_bus_config bc = s->bus;
    size_t i;
    fprintf(fp, "model = %s\n", cfg->model == TA_MODEL_PAPER ? "paper" : "dcm");
    fprintf(fp, "fuse_every = %u    # fuse the measurements averaged over this many epochs\n",
            (unsigned)cfg->fuse_every);
    for (i = 0; i < NKEYS; ++i) {
        const ta_real *v = (const ta_real *)(const void *)((const char *)cfg + KEYS[i].offset);
        if (KEYS[i].per_ins) {
            fprintf(fp, "ins1.%s = %.9g    # %s\n", KEYS[i].name, (double)v[0], KEYS[i].help);
            fprintf(fp, "ins2.%s = %.9g\n", KEYS[i].name, (double)v[1]);
        } else {
            fprintf(fp, "%s = %.9g    # %s\n", KEYS[i].name, (double)v[0], KEYS[i].help);
        }
    }
    for (i = 0; i < NBUS; ++i) {
        const uint32_t *v = bus_field(&bc, i);
        switch (BUS_KEYS[i].kind) {
        case 0: fprintf(fp, "bus.%s = 0x%X    # %s\n", BUS_KEYS[i].name, (unsigned)*v, BUS_KEYS[i].help); break;
        case 1: fprintf(fp, "bus.%s = %d    # %s\n", BUS_KEYS[i].name, bc.extended ? 1 : 0, BUS_KEYS[i].help); break;
        case 2: fprintf(fp, "bus.%s = %.9g    # %s\n", BUS_KEYS[i].name, *v * 1e-3, BUS_KEYS[i].help); break;
        default: fprintf(fp, "bus.%s = %.9g    # %s\n", BUS_KEYS[i].name, *v ? 1e6 / *v : 0.0, BUS_KEYS[i].help); break;
        }
    }
}
