#include "log.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

static int max_level = TA_LOG_INFO;

void ta_log_set_level(int level)
{
    max_level = level;
}

void ta_log(int level, const char *fmt, ...)
{
    static const char *names[8] = {"emerg", "alert", "crit", "error", "warning", "notice", "info", "debug"};
    static int journal = -1;
    char line[1024];
    va_list ap;
    if (level > max_level) {
        return;
    }
    if (journal < 0) {
        journal = getenv("JOURNAL_STREAM") != NULL;
    }
    va_start(ap, fmt);
    vsnprintf(line, sizeof line, fmt, ap);
    va_end(ap);
    if (journal) {
        fprintf(stderr, "<%d>%s\n", level, line);
    } else {
        fprintf(stderr, "twinalignd: %s: %s\n", names[level & 7], line);
    }
    fflush(stderr);
}
