/*
 * The configuration key table (twinalign/keys.h): one row per setting, and everything it
 * drives: defaults, ranges, the rules between keys, the state blob's configuration layout.
 */
#include <stdint.h>
#include <string.h>

#include "test_util.h"
#include "twinalign/bus.h"
#include "twinalign/keys.h"
#include "twinalign/transfer.h"
#include "twinalign/twinalign.h"

static void test_table_is_consistent(void **state)
{
    size_t n, i, j, bytes[3] = {0, 0, 0};
    const ta_key *k = ta_keys(&n);
    unsigned blob_max = 0;
    (void)state;
    assert_true(n >= 20);
    for (i = 0; i < n; ++i) {
        assert_non_null(k[i].name);
        assert_non_null(k[i].help);
        assert_non_null(k[i].unit);
        assert_true(k[i].group == TA_KEYS_FILTER || k[i].group == TA_KEYS_BUS ||
                    k[i].group == TA_KEYS_TRANSFER);
        assert_int_equal(strncmp(k[i].name, "bus.", 4) == 0, k[i].group == TA_KEYS_BUS);
        assert_int_equal(strncmp(k[i].name, "tx.", 3) == 0, k[i].group == TA_KEYS_TRANSFER);
        assert_true(k[i].kind != TA_KEY_ENUM || k[i].names != NULL);
        if (k[i].kind == TA_KEY_REAL) {
            assert_true(k[i].lo <= k[i].def && k[i].def <= k[i].hi);
        } else {
            assert_true(k[i].ilo <= k[i].ihi);
            assert_true((k[i].kind == TA_KEY_HZ && k[i].idef == 0) ||
                        (k[i].ilo <= k[i].idef && k[i].idef <= k[i].ihi));
        }
        assert_true(k[i].blob == 0 || k[i].group == TA_KEYS_FILTER); /* the blob is the filter's */
        blob_max = k[i].blob > blob_max ? k[i].blob : blob_max;
        bytes[k[i].group] += ta_key_value_size(&k[i]) * (k[i].per_ins ? 2u : 1u);
        assert_int_equal(ta_key_value_size(&k[i]),
                         k[i].kind == TA_KEY_REAL   ? sizeof(ta_real)
                         : k[i].kind == TA_KEY_ENUM ? sizeof(int)
                         : k[i].kind == TA_KEY_FLAG ? sizeof(int)
                                                    : sizeof(uint32_t));
        for (j = 0; j < i; ++j) {
            assert_true(strcmp(k[i].name, k[j].name) != 0);          /* names unique */
            assert_true(k[i].blob == 0 || k[i].blob != k[j].blob);   /* blob places unique */
            assert_true(k[i].group != k[j].group || k[i].offset != k[j].offset);
        }
        assert_ptr_equal(ta_key_find(k[i].name, NULL), &k[i]);
    }
    /* every filter key is in the blob, at places 1..N */
    for (i = 0, j = 0; i < n; ++i) {
        j += k[i].group == TA_KEYS_FILTER;
    }
    assert_int_equal(blob_max, j);
    /* every field of both structures has a row: what the rows leave is padding. In float
     * every field is 4 bytes (the enum at most), so a missing one shows; in double the padding
     * around the enum and the last uint32_t is 8 bytes */
    assert_true(bytes[0] <= sizeof(ta_config) &&
                sizeof(ta_config) - bytes[0] < sizeof(uint32_t) * (sizeof(ta_real) == 4 ? 1 : 3));
    assert_true(bytes[1] <= sizeof(ta_bus_config) &&
                sizeof(ta_bus_config) - bytes[1] < sizeof(uint32_t));
    /* all ta_real but the last, tx.orientation's int: at most its padding in double */
    assert_true(bytes[2] <= sizeof(ta_tx_config) && sizeof(ta_tx_config) - bytes[2] < sizeof(ta_real));
}

static void test_defaults_come_from_the_table(void **state)
{
    ta_config c;
    ta_bus_config b;
    ta_tx_config x;
    size_t n, i;
    const ta_key *k = ta_keys(&n);
    (void)state;
    memset(&c, 0x5A, sizeof c);
    memset(&x, 0x5A, sizeof x);
    ta_config_default(&c);
    ta_bus_config_default(&b);
    ta_tx_config_default(&x);
    assert_null(ta_config_problem(&c));
    assert_null(ta_bus_config_problem(&b));
    assert_null(ta_tx_config_problem(&x));
    for (i = 0; i < n; ++i) {
        const void *cfg = k[i].group == TA_KEYS_BUS ? (const void *)&b
                          : k[i].group == TA_KEYS_TRANSFER ? (const void *)&x : (const void *)&c;
        const void *p = ta_key_field_const(&k[i], cfg, 1);
        assert_true(ta_key_in_range(&k[i], cfg, 0) && ta_key_in_range(&k[i], cfg, 1));
        if (k[i].kind == TA_KEY_REAL) {
            assert_true(*(const ta_real *)p == k[i].def);
        }
    }
    /* the documented defaults */
    assert_true(c.rate_hz == 200 && c.fuse_every == 8 && c.model == TA_MODEL_DCM);
    assert_true(c.gyro_bias_dph[0] == TA_R(0.01) && c.gyro_bias_dph[1] == TA_R(0.01));
    assert_true(b.ins_base[0] == 0x100 && b.ins_base[1] == 0x110 && b.out_base == 0x180);
    assert_true(b.out_period_us == 100000 && b.status_period_us == 1000000 && !b.extended);
}

static void test_find_per_ins_and_fields(void **state)
{
    int ins = 7;
    ta_config c;
    ta_bus_config b;
    const ta_key *k = ta_key_find("ins2.gyro_bias_dph", &ins);
    (void)state;
    ta_config_default(&c);
    assert_non_null(k);
    assert_int_equal(ins, 1);
    assert_ptr_equal(ta_key_field(k, &c, 1), &c.gyro_bias_dph[1]);
    assert_ptr_equal(ta_key_field(k, &c, 0), &c.gyro_bias_dph[0]);
    assert_ptr_equal(ta_key_find("gyro_bias_dph", &ins), k);
    assert_int_equal(ins, -1);
    assert_null(ta_key_find("ins1.rate_hz", &ins));   /* not a per-INS key */
    assert_null(ta_key_find("ins3.gyro_bias_dph", &ins));
    assert_null(ta_key_find("gyro_bias", &ins));
    assert_null(ta_key_find(NULL, &ins));
    assert_null(ta_key_field(NULL, &c, 0));
    assert_ptr_equal(ta_key_field(ta_key_find("bus.pair_max_span_ms", NULL), &b, 0),
                     &b.pair_max_span_us);
    assert_ptr_equal(ta_key_field(ta_key_find("bus.ins2_base", NULL), &b, 0), &b.ins_base[1]);
}

static void test_ranges_and_rules(void **state)
{
    ta_config c;
    ta_bus_config b;
    (void)state;
    ta_config_default(&c);
    c.vel_noise_mps = TA_R(1e-9);               /* below the physical floor */
    assert_string_equal(ta_config_problem(&c), "vel_noise_mps");
    ta_config_default(&c);
    c.accel_bias_ug[1] = -1;
    assert_string_equal(ta_config_problem(&c), "accel_bias_ug");
    ta_config_default(&c);
    c.model = 7;
    assert_string_equal(ta_config_problem(&c), "model");
    /* each value in range, together not: the rule names both keys */
    ta_config_default(&c);
    c.rate_hz = 5;                              /* 0.1 s max gap < one 0.2 s epoch */
    assert_non_null(strstr(ta_config_problem(&c), "max_gap_s, rate_hz"));
    c.max_gap_s = TA_R(0.5);
    assert_null(ta_config_problem(&c));
    {
        ta_filter f;
        assert_int_equal(ta_init(&f, &c), TA_OK);
    }
    ta_bus_config_default(&b);
    b.ins_base[1] = 0x103;
    assert_non_null(strstr(ta_bus_config_problem(&b), "bus.ins1_base, bus.ins2_base"));
    b.ins_base[0] = 0x110;
    b.ins_base[1] = 0x100;                      /* swapped: fine in either order */
    assert_null(ta_bus_config_problem(&b));
    {   /* vendor profiles: their IDs (SBG 0x100..0x137) moved by the offsets */
        ta_bus_config v = b;
        v.profile[0] = v.profile[1] = TA_PROFILE_SBG;
        assert_non_null(strstr(ta_bus_config_problem(&v), "INS1's and INS2's IDs overlap"));
        v.id_offset[1] = 0x200;                 /* INS2 at 0x300..0x337 */
        assert_null(ta_bus_config_problem(&v));
        v.profile[0] = TA_PROFILE_TWINALIGN;    /* INS1 at 0x110..0x115: clear of 0x300 */
        assert_null(ta_bus_config_problem(&v));
        v.id_offset[1] = 0;                     /* 0x100..0x137 holds 0x110 */
        assert_non_null(strstr(ta_bus_config_problem(&v), "IDs overlap"));
        v.id_offset[1] = 0x60;                  /* 0x160..0x197 holds the outputs' 0x180 */
        assert_non_null(strstr(ta_bus_config_problem(&v), "bus.ins2_id_offset, bus.out_base"));
        v.id_offset[1] = 0x6C9;                 /* 0x7C9..0x800: beyond 11 bits */
        assert_non_null(strstr(ta_bus_config_problem(&v), "bus.ins2_id_offset, bus.extended"));
        v.extended = 1;
        assert_null(ta_bus_config_problem(&v));
        v.profile[1] = 5;                       /* no such profile */
        assert_non_null(strstr(ta_bus_config_problem(&v), "bus.ins2_profile"));
        v.profile[1] = TA_PROFILE_IMU;          /* a raw IMU: INS2 only */
        assert_null(ta_bus_config_problem(&v));
        v.profile[0] = TA_PROFILE_IMU;
        assert_non_null(strstr(ta_bus_config_problem(&v), "bus.ins1_profile"));
    }
    b.out_base = 0x7FC;                         /* 0x7FC..0x801 does not fit in 11 bits */
    assert_non_null(strstr(ta_bus_config_problem(&b), "bus.out_base, bus.extended"));
    b.extended = 1;
    assert_null(ta_bus_config_problem(&b));
    b.out_period_us = 0;                        /* 0 Hz: no outputs, allowed */
    assert_null(ta_bus_config_problem(&b));
    b.epoch_timeout_us = 0;
    assert_string_equal(ta_bus_config_problem(&b), "bus.epoch_timeout_ms");
}

static void test_equal(void **state)
{
    ta_config a, b;
    (void)state;
    ta_config_default(&a);
    ta_config_default(&b);
    assert_true(ta_keys_equal(TA_KEYS_FILTER, &a, &b));
    b.accel_vrw_ugpshz[1] = TA_R(0.3);
    assert_false(ta_keys_equal(TA_KEYS_FILTER, &a, &b));
    b = a;
    b.fuse_every = 2;
    assert_false(ta_keys_equal(TA_KEYS_FILTER, &a, &b));
}

static uint32_t le32(const uint8_t *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

/* The blob's layout is part of the state files on vehicles: it changes only with its version. */
static void test_blob_layout_is_stable(void **state)
{
    static ta_filter f;
    static uint8_t buf[8192];
    ta_config c;
    ta_real r;
    const size_t reals = 21 + 9 + 4 + TA_NX + TA_NX * (TA_NX - 1) / 2 + TA_NX + 4 + 3 + (TA_NX - TA_NY) +
                         3 + 5 + 3 + 3 + 9 + 9 + 2 + 8 + 3 + 9 + 3 + 6 + 5 + 30 +
                         2 + 2 * 10 +  /* version 6: consistency_window_s, noise_learn_max,
                                          the two monitors */
                         1 + 12 + 12 * TA_CHANGES_KEPT; /* version 7: the vertical difference, a
                                                            change open, those found */
    (void)state;
    assert_int_equal(ta_blob_size(), 8 + reals * sizeof(ta_real) +
                     4 * (2 + 10 + 9 + 9 + 1 + 10 * TA_QZ_PERIODS + 2 + 2 * (5 + 2) +
                          2 + 2 + 2 + 1 + 5 * TA_CHANGES_KEPT) + 4);
    ta_config_default(&c);
    c.model = TA_MODEL_PAPER;
    c.fuse_every = 3;
    c.gyro_bias_dph[1] = TA_R(0.25);
    assert_int_equal(ta_init(&f, &c), TA_OK);
    assert_int_equal(ta_save(&f, buf, sizeof buf), ta_blob_size());
    assert_memory_equal(buf, "TAFS\x07\x00", 6);            /* version 7 */
    memcpy(&r, buf + 8, sizeof r);
    assert_true(r == 200);                                  /* rate_hz first */
    memcpy(&r, buf + 8 + 3 * sizeof r, sizeof r);
    assert_true(r == TA_R(0.25));                           /* INS2's gyro_bias_dph */
    assert_int_equal(le32(buf + 8 + 21 * sizeof r), 1);     /* then model, */
    assert_int_equal(le32(buf + 12 + 21 * sizeof r), 3);    /* fuse_every, */
    memcpy(&r, buf + 16 + 22 * sizeof r, sizeof r);
    assert_true(r == 20);                                   /* time_offset_sigma_ms */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_table_is_consistent),
        cmocka_unit_test(test_defaults_come_from_the_table),
        cmocka_unit_test(test_find_per_ins_and_fields),
        cmocka_unit_test(test_ranges_and_rules),
        cmocka_unit_test(test_equal),
        cmocka_unit_test(test_blob_layout_is_stable),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
