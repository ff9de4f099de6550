/* The CSV number parser returns exactly what strtod returns, on every form it meets. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "ins_csv.h"

static void same(const char *s)
{
    char *e1, *e2;
    const double a = ta_csv_parse_number(s, &e1), b = strtod(s, &e2);
    if (memcmp(&a, &b, sizeof a) != 0 || e1 != e2) {
        print_error("'%s': %.17g (end +%d) vs strtod %.17g (end +%d)\n", s, a, (int)(e1 - s), b,
                    (int)(e2 - s));
        fail();
    }
}

static void test_random_decimals(void **state)
{
    static const char *const fmt[] = {"%.10f", "%.6f", "%.4f", "%.7f", "%.1f", "%.0f", "%.12f"};
    char buf[64];
    unsigned long x = 88172645463325252ul;
    int i;
    (void)state;
    for (i = 0; i < 200000; ++i) {
        double v;
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        v = ((double)(x % 2000000001ul) - 1e9) * pow(10.0, (double)((int)((x >> 40) % 7) - 6));
        snprintf(buf, sizeof buf, fmt[i % 7], v);
        same(buf);
        strcat(buf, ",12");
        same(buf);
    }
}

static void test_other_forms(void **state)
{
    static const char *const cases[] = {
        "0", "-0", "+5", "-0.0000000001", "359.9999999999", "1e-7", "3.5E2", "123456789012345678",
        "0.12345678901234567890", "inf", "nan", "-", ".", ".5", "5.", "1,2", "1x", "", "  7",
        "9007199254740993", "4.9406564584124654e-324", "116.3400000000", "-33.8688197000"};
    size_t i;
    (void)state;
    for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        same(cases[i]);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_random_decimals),
        cmocka_unit_test(test_other_forms),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
