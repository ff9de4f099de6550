/* Logging to stderr in a form journald understands: "<N>" priority prefixes when stderr is the
 * journal (JOURNAL_STREAM set), "twinalignd: level: " otherwise. */
#ifndef TWINALIGN_LOG_H
#define TWINALIGN_LOG_H

enum { TA_LOG_ERR = 3, TA_LOG_WARNING = 4, TA_LOG_NOTICE = 5, TA_LOG_INFO = 6, TA_LOG_DEBUG = 7 };

/** Messages above this priority number are dropped (default TA_LOG_INFO). */
void ta_log_set_level(int level);

/** One line (no trailing newline needed), printf-style. */
void ta_log(int level, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

#endif
