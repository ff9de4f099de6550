/* Configuration as text: the core's key table (twinalign/keys.h) parsed and printed. */
#include "config_file.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int ta_config_has_key(const char *key)
{
    return ta_key_find(key, NULL) != NULL || strcmp(key, "tx.slave_grade") == 0 ||
           strcmp(key, "tx.axes") == 0 || ta_guide_key_known(key);
}

int ta_config_equal(const ta_config *a, const ta_config *b)
{
    return ta_keys_equal(TA_KEYS_FILTER, a, b);
}

void ta_settings_default(ta_settings *s)
{
    ta_config_default(&s->filter);
    ta_bus_config_default(&s->bus);
    ta_tx_config_default(&s->tx);
    ta_guide_config_default(&s->guide);
    s->tx_grade = -1;
    s->tx_explicit = 0;
}

/* The keys a slave grade sets, in the order of its bits in tx_explicit. */
static const char *const GRADE_KEYS[6] = {"tx.gyro_bias_dph", "tx.accel_bias_mg",
                                          "tx.gyro_arw_dpsh", "tx.accel_vrw_ugpshz",
                                          "tx.gyro_bias_rw_dph_sqrth", "tx.accel_bias_rw_ug_sqrts"};
static const char *const GRADES[4] = {"consumer", "industrial", "tactical", "navigation"};

/* tx.slave_grade: the grade's values for the keys not set on their own. */
static int set_grade(ta_settings *s, const char *value, char *err, size_t errlen)
{
    ta_tx_config g = s->tx;
    ta_real *const field[6] = {&s->tx.gyro_bias_dph, &s->tx.accel_bias_mg, &s->tx.gyro_arw_dpsh,
                               &s->tx.accel_vrw_ugpshz, &s->tx.gyro_bias_rw_dph_sqrth,
                               &s->tx.accel_bias_rw_ug_sqrts};
    int i, grade = -1;
    for (i = 0; i < 4; ++i) {
        if (strcmp(value, GRADES[i]) == 0) {
            grade = i;
        }
    }
    if (grade < 0) {
        snprintf(err, errlen, "tx.slave_grade: expected one of consumer, industrial, tactical, "
                 "navigation, got '%s'", value);
        return -1;
    }
    (void)ta_tx_config_grade(&g, (ta_tx_grade)grade);
    {
        const ta_real v[6] = {g.gyro_bias_dph, g.accel_bias_mg, g.gyro_arw_dpsh,
                              g.accel_vrw_ugpshz, g.gyro_bias_rw_dph_sqrth,
                              g.accel_bias_rw_ug_sqrts};
        for (i = 0; i < 6; ++i) {
            if (!(s->tx_explicit & (1u << i))) {
                *field[i] = v[i];
            }
        }
    }
    s->tx_grade = grade;
    return 0;
}

/* tx.axes: a bracket known by its axes (ta_tx_config_axes): the nominal mounting's three angles
 * and tx.orientation = nominal, printed as those keys. */
static int set_axes(ta_settings *s, const char *value, char *err, size_t errlen)
{
    if (ta_tx_config_axes(&s->tx, value) != TA_OK) {
        snprintf(err, errlen, "tx.axes: expected where the slave's x, y, z point, three of "
                 "r l f b u d naming each of the three directions once and right-handed (e.g. "
                 "rfu, flu, frd, rbd), got '%s'", value);
        return -1;
    }
    return 0;
}

const char *ta_settings_grade_name(const ta_settings *s)
{
    return s->tx_grade >= 0 && s->tx_grade < 4 ? GRADES[s->tx_grade] : NULL;
}

static void *group_of(ta_settings *s, const ta_key *k)
{
    return k->group == TA_KEYS_BUS ? (void *)&s->bus
           : k->group == TA_KEYS_TRANSFER ? (void *)&s->tx : (void *)&s->filter;
}

/* The text of a key's range, for error messages. */
static void range_text(const ta_key *k, char *buf, size_t len)
{
    switch (k->kind) {
    case TA_KEY_REAL:
        snprintf(buf, len, "[%.9g, %.9g] %s", (double)k->lo, (double)k->hi, k->unit);
        break;
    case TA_KEY_MS:
        snprintf(buf, len, "[%.9g, %.9g] ms", k->ilo * 1e-3, k->ihi * 1e-3);
        break;
    case TA_KEY_HZ:
        snprintf(buf, len, "0 or [%.9g, %.9g] Hz", 1e6 / k->ihi, 1e6 / k->ilo);
        break;
    case TA_KEY_ID:
        snprintf(buf, len, "[0x%X, 0x%X]", (unsigned)k->ilo, (unsigned)k->ihi);
        break;
    default:
        snprintf(buf, len, "[%u, %u]%s%s", (unsigned)k->ilo, (unsigned)k->ihi,
                 k->unit[0] ? " " : "", k->unit);
        break;
    }
}

/* Parse value as k's kind into the field at p. Returns 0, 1 (not of the kind), 2 (range). */
static int parse_value(const ta_key *k, const char *value, void *p)
{
    char *end;
    errno = 0;
    if (k->kind == TA_KEY_ENUM) {
        const char *n = k->names;
        uint32_t i;
        const size_t len = strlen(value);
        for (i = 0; n != NULL && *n != '\0'; ++i) {
            const size_t w = strcspn(n, "|");
            if (w == len && strncmp(n, value, w) == 0) {
                *(int *)p = (int)i;
                return 0;
            }
            n += w + (n[w] == '|');
        }
        return 1;
    }
    if (k->kind == TA_KEY_UINT || k->kind == TA_KEY_ID || k->kind == TA_KEY_FLAG) {
        const unsigned long long v = strtoull(value, &end, k->kind == TA_KEY_ID ? 0 : 10);
        if (end == value || *end != '\0' || errno != 0 || value[0] == '-' || value[0] == '+') {
            return 1;
        }
        if (v < k->ilo || v > k->ihi) {
            return 2;
        }
        if (k->kind == TA_KEY_FLAG) {
            *(int *)p = (int)v;
        } else {
            *(uint32_t *)p = (uint32_t)v;
        }
        return 0;
    }
    {
        const double v = strtod(value, &end);
        double us;
        if (end == value || *end != '\0' || errno == ERANGE || !isfinite(v)) {
            return 1;
        }
        if (k->kind == TA_KEY_REAL) {
            ta_real r;
            if (!(fabs(v) <= 3e38)) { /* beyond float: the cast below would be undefined */
                return 2;
            }
            r = (ta_real)v;           /* compared in the scalar type, as ta_init will */
            if (!(r >= k->lo && r <= k->hi)) {
                return 2;
            }
            *(ta_real *)p = r;
            return 0;
        }
        if (!(v >= 0)) {
            return 2;
        }
        if (k->kind == TA_KEY_HZ && v == 0) {
            *(uint32_t *)p = 0;
            return 0;
        }
        us = k->kind == TA_KEY_MS ? v * 1e3 : 1e6 / v;
        if (!(us >= k->ilo && us <= k->ihi)) {
            return 2;
        }
        *(uint32_t *)p = (uint32_t)llround(us);
        return 0;
    }
}

int ta_settings_set(ta_settings *s, const char *key, const char *value, char *err, size_t errlen)
{
    static const char *const expect[] = {"a number", "a whole number", "", "0 or 1",
                                         "a CAN ID (0x... allowed)", "a number [ms]",
                                         "a number [Hz]"};
    int ins;
    const ta_key *k;
    ta_settings trial = *s;
    int rc, i;
    if (strcmp(key, "tx.slave_grade") == 0) {
        return set_grade(s, value, err, errlen);
    }
    if (strcmp(key, "tx.axes") == 0) {
        return set_axes(s, value, err, errlen);
    }
    if (ta_guide_key_known(key)) {
        return ta_guide_key_set(&s->guide, key, value, err, errlen);
    }
    k = ta_key_find(key, &ins);
    for (i = 0; i < 6; ++i) {
        if (strcmp(key, GRADE_KEYS[i]) == 0) {
            trial.tx_explicit |= 1u << i;   /* a key set on its own wins over any grade */
        }
    }
    if (k == NULL) {
        snprintf(err, errlen, "%s: unknown key", key);
        return -1;
    }
    for (i = ins < 0 ? 0 : ins; i <= (ins < 0 ? (k->per_ins ? 1 : 0) : ins); ++i) {
        rc = parse_value(k, value, ta_key_field(k, group_of(&trial, k), i));
        if (rc == 1 && k->kind == TA_KEY_ENUM) {
            char names[64];
            size_t j;
            snprintf(names, sizeof names, "%s", k->names);
            for (j = 0; names[j] != '\0'; ++j) {
                if (names[j] == '|') {
                    names[j] = ',';
                }
            }
            /* "expected dcm or paper" for two names */
            if (strchr(names, ',') != NULL && strchr(strchr(names, ',') + 1, ',') == NULL) {
                *strchr(names, ',') = '\0';
                snprintf(err, errlen, "%s: expected %s or %s, got '%s'", key, names,
                         names + strlen(names) + 1, value);
            } else {
                snprintf(err, errlen, "%s: expected one of %s, got '%s'", key, names, value);
            }
            return -1;
        }
        if (rc == 1) {
            snprintf(err, errlen, "%s: expected %s, got '%s'", key, expect[k->kind], value);
            return -1;
        }
        if (rc == 2) {
            char range[96];
            range_text(k, range, sizeof range);
            snprintf(err, errlen, "%s: value %s out of range %s (%s)", key, value, range, k->help);
            return -1;
        }
    }
    *s = trial;
    return 0;
}

int ta_settings_check(const ta_settings *s, char *err, size_t errlen)
{
    const char *why = ta_config_problem(&s->filter);
    if (why == NULL) {
        why = ta_bus_config_problem(&s->bus);
    }
    if (why == NULL) {
        why = ta_tx_config_problem(&s->tx);
    }
    if (why == NULL) {
        why = ta_guide_config_problem(&s->guide);
    }
    if (why == NULL) {
        return 0;
    }
    if (ta_key_find(why, NULL) != NULL) {
        snprintf(err, errlen, "%s: out of range", why);
    } else {
        snprintf(err, errlen, "%s", why);
    }
    return -1;
}

/* The next line of fp into line (NUL-terminated, newline dropped). Returns 1, 0 at the end,
 * -1 for a line longer than cap - 1 (the rest of it is consumed). */
static int read_line(FILE *fp, char *line, size_t cap)
{
    size_t n = 0;
    int c, too_long = 0;
    while ((c = getc(fp)) != EOF && c != '\n') {
        if (n + 1 < cap) {
            line[n++] = (char)c;
        } else {
            too_long = 1;
        }
    }
    line[n] = '\0';
    if (c == EOF && n == 0 && !too_long) {
        return 0;
    }
    return too_long ? -1 : 1;
}

static char *trim(char *p)
{
    char *e;
    while (*p == ' ' || *p == '\t') {
        ++p;
    }
    e = p + strlen(p);
    while (e > p && (e[-1] == '\r' || e[-1] == ' ' || e[-1] == '\t')) {
        *--e = '\0';
    }
    return p;
}

int ta_settings_load(ta_settings *s, const char *path, ta_settings_extra extra, void *user,
                     char *err, size_t errlen)
{
    FILE *fp = fopen(path, "r");
    if (fp == NULL) {
        snprintf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
        return -1;
    }
    return ta_settings_load_stream(s, fp, path, extra, user, err, errlen);
}

int ta_settings_load_stream(ta_settings *s, void *stdio_file, const char *path,
                            ta_settings_extra extra, void *user, char *err, size_t errlen)
{
    FILE *fp = (FILE *)stdio_file;
    char line[TA_CONFIG_LINE_MAX + 2], msg[320];
    long n = 0;
    int rc;
    while ((rc = read_line(fp, line, sizeof line - 1)) != 0) {
        char *p, *eq, *key, *val, *hash;
        ++n;
        if (rc < 0) {
            snprintf(err, errlen, "%s:%ld: line longer than %d characters", path, n,
                     TA_CONFIG_LINE_MAX);
            fclose(fp);
            return -1;
        }
        if ((hash = strchr(line, '#')) != NULL) {
            *hash = '\0';
        }
        p = trim(line);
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
        key = trim(p);
        val = trim(eq + 1);
        if (extra != NULL && !ta_config_has_key(key)) {
            const int x = extra(user, key, val, msg, sizeof msg);
            if (x == 0) {
                continue;
            }
            if (x < 0) {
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
    if (ferror(fp)) {
        snprintf(err, errlen, "%s: read failed: %s", path, strerror(errno));
        fclose(fp);
        return -1;
    }
    fclose(fp);
    return 0;
}

/* Significant digits of the integer part of |v| (1 below 1): %g then needs no exponent. */
static int int_digits(double v)
{
    int d = 1;
    v = fabs(v);
    while (v >= 10 && d < 17) {
        v /= 10;
        ++d;
    }
    return d;
}

/* The shortest decimal that reads back as v (the scalar type's own rounding). */
static void print_real(FILE *fp, ta_real v)
{
    char buf[40];
    int p;
    for (p = int_digits((double)v); p <= 17; ++p) {
        snprintf(buf, sizeof buf, "%.*g", p, (double)v);
        if ((ta_real)strtod(buf, NULL) == v) {
            break;
        }
    }
    fputs(buf, fp);
}

/* The shortest rate in Hz whose period rounds back to period_us. */
static void print_rate(FILE *fp, uint32_t period_us)
{
    char buf[40];
    int p;
    for (p = int_digits(1e6 / period_us); p <= 17; ++p) {
        snprintf(buf, sizeof buf, "%.*g", p, 1e6 / period_us);
        if (llround(1e6 / strtod(buf, NULL)) == (long long)period_us) {
            break;
        }
    }
    fputs(buf, fp);
}

static void print_value(FILE *fp, const ta_key *k, const void *p)
{
    switch (k->kind) {
    case TA_KEY_REAL: print_real(fp, *(const ta_real *)p); break;
    case TA_KEY_ENUM: {
        const char *n = k->names;
        int i = *(const int *)p;
        while (i-- > 0 && strchr(n, '|') != NULL) {
            n = strchr(n, '|') + 1;
        }
        fprintf(fp, "%.*s", (int)strcspn(n, "|"), n);
        break;
    }
    case TA_KEY_FLAG: fprintf(fp, "%d", *(const int *)p ? 1 : 0); break;
    case TA_KEY_ID: fprintf(fp, "0x%X", (unsigned)*(const uint32_t *)p); break;
    case TA_KEY_MS: fprintf(fp, "%.9g", *(const uint32_t *)p * 1e-3); break;
    case TA_KEY_HZ: {
        const uint32_t v = *(const uint32_t *)p;
        if (v == 0) {
            fputs("0", fp);
        } else {
            print_rate(fp, v);
        }
        break;
    }
    default: fprintf(fp, "%u", (unsigned)*(const uint32_t *)p); break;
    }
}

void ta_settings_print(const ta_settings *s, void *stdio_file)
{
    FILE *fp = (FILE *)stdio_file;
    ta_settings copy = *s;
    size_t n, i;
    const ta_key *keys = ta_keys(&n);
    for (i = 0; i < n; ++i) {
        const ta_key *k = &keys[i];
        int ins;
        for (ins = 0; ins <= (k->per_ins ? 1 : 0); ++ins) {
            fprintf(fp, "%s%s = ", k->per_ins ? (ins ? "ins2." : "ins1.") : "", k->name);
            print_value(fp, k, ta_key_field(k, group_of(&copy, k), ins));
            if (ins == 0) {
                fprintf(fp, "    # %s", k->help);
            }
            fputc('\n', fp);
        }
    }
    if (ta_settings_grade_name(s) != NULL) {
        fprintf(fp, "tx.slave_grade = %s    # the slave's grade: the six tx bias and noise keys "
                "above, those not set on their own\n", ta_settings_grade_name(s));
    }
    ta_guide_keys_print(&s->guide, fp);
}
