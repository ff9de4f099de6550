/* The candump line parser and formatter (src/host/candump.c): what the fuzzer found, kept. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "candump.h"

static void round_trip(const char *line, uint32_t id, uint8_t len, uint8_t flags)
{
    char again[256], iface[32], iface2[32], err[128];
    ta_can_frame f, g;
    int64_t t, t2;
    memset(&f, 0xA5, sizeof f);                /* whatever the caller's frame held before */
    memset(&g, 0x5A, sizeof g);
    assert_int_equal(ta_candump_parse(line, &t, iface, sizeof iface, &f, err, sizeof err), 1);
    assert_int_equal(f.id, id);
    assert_int_equal(f.len, len);
    assert_int_equal(f.flags, flags);
    assert_true(ta_candump_format(again, sizeof again, t, iface, &f) > 0);
    again[strcspn(again, "\n")] = '\0';
    assert_int_equal(ta_candump_parse(again, &t2, iface2, sizeof iface2, &g, err, sizeof err), 1);
    assert_true(t == t2 && g.id == f.id && g.len == f.len && g.flags == f.flags);
    assert_memory_equal(g.data, f.data, f.len > 8 ? f.len : 8);
    assert_string_equal(iface, iface2);
}

/* fuzz_candump: a remote request with a DLC ("#R1") lost its DLC when written back, and its
 * data bytes were whatever the frame held before */
static void test_remote_request_keeps_its_dlc(void **state)
{
    (void)state;
    round_trip("(0.04) 0 110#r1", 0x110, 1, 4);
    round_trip("(0.400000) can0 130#R8", 0x130, 8, 4);
    round_trip("(0.5) can0 131#R", 0x131, 0, 4);
    round_trip("(12.000001) vcan0 100#0011223344556677", 0x100, 8, 0);
    round_trip("(1.5) can1 18FF0100#01", 0x18FF0100, 1, 1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_remote_request_keeps_its_dlc),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
