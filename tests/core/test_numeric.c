/* The core's integer and time helpers (math/numeric.h): the same results as C's own operators,
 * without the 64-bit libgcc calls a 32-bit target would make for them. */
#include "test_util.h"

#include "math/numeric.h"

static int64_t floor_ref(int64_t a, int64_t n)
{
    const int64_t q = a / n;
    return (a % n != 0 && a < 0) ? q - 1 : q;
}

static void test_div_floor(void **state)
{
    const int64_t as[] = {0, 1, -1, 999, 1000, -999, -1000, -1001, INT64_C(1234567890123),
                          INT64_C(-1234567890123), INT64_C(8640000000000), INT64_MAX,
                          INT64_MIN, INT64_MIN + 1, INT64_MAX - 1, INT64_C(-9876543210987654)};
    const uint32_t ns[] = {1, 2, 3, 7, 16, 25, 1000, 20000, 40000, 65535};
    size_t i, j;
    (void)state;
    for (i = 0; i < sizeof as / sizeof as[0]; ++i) {
        for (j = 0; j < sizeof ns / sizeof ns[0]; ++j) {
            uint32_t r = 99999;
            const int64_t q = ta_div_floor(as[i], ns[j], &r);
            const int64_t want = floor_ref(as[i], (int64_t)ns[j]);
            assert_true(q == want);
            assert_true(r < ns[j]);
            /* a = n q + r, in unsigned arithmetic so that INT64_MIN's case does not overflow */
            assert_true((uint64_t)as[i] == (uint64_t)want * ns[j] + r);
            assert_true(ta_div_floor(as[i], ns[j], NULL) == want);
        }
    }
}

static void test_us_real(void **state)
{
    const int64_t ts[] = {0, 1, -1, 5000, -5000, INT32_MAX, INT32_MIN, INT32_MIN + 1,
                          INT64_C(2147483648), INT64_C(-2147483649), INT64_C(604800000000),
                          INT64_C(-604800000000), INT64_C(86400000000123),
                          INT64_C(4611686018427387904)};
    size_t i;
    (void)state;
    for (i = 0; i < sizeof ts / sizeof ts[0]; ++i) {
        const ta_real got = ta_us_real(ts[i]);
        if (ts[i] >= INT32_MIN && ts[i] <= INT32_MAX) {
            assert_true(got == (ta_real)ts[i]);          /* the direct cast, bit for bit */
        } else {
            /* beyond: within the two roundings of hi * 2^32 + lo */
            assert_close((double)got, (double)ts[i], 2.0 * (double)TA_REAL_EPS * fabs((double)ts[i]));
        }
    }
    /* exact in double wherever the value is (2^53) */
    assert_true((double)ta_us_real(INT64_C(9007199254740991)) == 9007199254740991.0 ||
                sizeof(ta_real) == sizeof(float));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_div_floor),
        cmocka_unit_test(test_us_real),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
