/*
 * The configuration text (src/host/config_file.c) on any file. Invariants: it is refused with
 * a path:line message, or taken; a configuration that is taken and valid as a whole prints
 * (--print-config) into text that reads back to the very same settings.
 */
#include <stdint.h>
#include <string.h>

#include "config_file.h"
#include "fuzz_util.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static ta_settings s, back;
    char err[512];
    char *text = NULL;
    size_t len = 0;
    FILE *fp;
    if (size == 0 || (fp = fmemopen((void *)(uintptr_t)data, size, "r")) == NULL) {
        return 0;
    }
    ta_settings_default(&s);
    if (ta_settings_load_stream(&s, fp, "fuzz.conf", NULL, NULL, err, sizeof err) != 0) {
        FUZZ_REQUIRE(strncmp(err, "fuzz.conf:", 10) == 0);
        return 0;
    }
    if (ta_settings_check(&s, err, sizeof err) != 0) {
        FUZZ_REQUIRE(err[0] != '\0');
        return 0;
    }
    fp = open_memstream(&text, &len);
    FUZZ_REQUIRE(fp != NULL);
    ta_settings_print(&s, fp);
    fclose(fp);
    fp = fmemopen(text, len, "r");
    FUZZ_REQUIRE(fp != NULL);
    ta_settings_default(&back);
    FUZZ_REQUIRE(ta_settings_load_stream(&back, fp, "printed", NULL, NULL, err, sizeof err) == 0);
    FUZZ_REQUIRE(ta_settings_check(&back, err, sizeof err) == 0);
    FUZZ_REQUIRE(ta_config_equal(&s.filter, &back.filter));
    FUZZ_REQUIRE(ta_keys_equal(TA_KEYS_BUS, &s.bus, &back.bus));
    free(text);
    return 0;
}
