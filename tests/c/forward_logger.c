/* The host's logger for the Rust tests. fmi2CallbackLogger is variadic, and stable Rust cannot
 * define a variadic function, so this one, in portable C, takes the message out of the variadic
 * arguments and forwards it to a Rust sink. Only the format "%s" is expanded (the only one the
 * FMUs may use); any other format is forwarded as the message, and the sink sees the format it
 * was given, so a test can tell. */
#include <stdarg.h>
#include <string.h>

typedef void (*sink_fn)(void *env, int status, const char *category, const char *format,
                        const char *message);

typedef struct {
    sink_fn sink;
    void *env;
} forward;

void forward_logger(void *env, const char *instance, int status, const char *category,
                    const char *format, ...) {
    const forward *f = env;
    const char *message = format;
    (void)instance;
    if (format != NULL && strcmp(format, "%s") == 0) {
        va_list ap;
        va_start(ap, format);
        message = va_arg(ap, const char *);
        va_end(ap);
    }
    f->sink(f->env, status, category, format, message);
}
