/* xts_main.c: a test script's driver.  Runs each chosen assertion in its
 * own forked client under a time limit and writes one journal line per
 * assertion.  Models xts/TET's per-test-purpose isolation (a crash or hang in
 * one assertion cannot take the others' results with it); approximates the
 * TET journal with a tab-separated line (README.md).
 */
#include "xts.h"
#include "xts_internal.h"

#include <errno.h>
#include <poll.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

static const char *const result_names[] = {"PASS", "FAIL", "UNRESOLVED",
                                           "UNSUPPORTED"};

static int report_fd = -1; /* the child's end of the result pipe */

void xts_report(int result, const char *detail)
{
    char buf[1200];
    int n = snprintf(buf, sizeof buf, "%s\t%s\n", result_names[result],
                     detail ? detail : "");
    if (n > (int)sizeof buf - 1)
        n = (int)sizeof buf - 1;
    if (report_fd >= 0 && write(report_fd, buf, (size_t)n) < 0)
        _exit(XTS_EXIT_NOREPORT);
}

static _Noreturn void vfinish(xts_ctx *t, int result, const char *fmt,
                              va_list ap)
{
    char detail[1024];
    vsnprintf(detail, sizeof detail, fmt, ap);
    (void)t;
    xts_report(result, detail);
    _exit(0);
}

void xts_fail(xts_ctx *t, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vfinish(t, 1, fmt, ap);
}

void xts_unresolved(xts_ctx *t, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vfinish(t, 2, fmt, ap);
}

void xts_unsupported(xts_ctx *t, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vfinish(t, 3, fmt, ap);
}

static int run_child(const char *func, const xts_assertion *a,
                     const char *display, int wfd)
{
    report_fd = wfd;
    xts_ctx t;
    memset(&t, 0, sizeof t);
    t.func = func;
    t.number = a->number;
    t.param = a->param;
    if (!xts_setup(&t, display, (a->flags & XTS_ANY_DEPTH) != 0))
        _exit(XTS_EXIT_NODISPLAY);
    a->fn(&t);
    xts_sync(&t);
    xts_report(0, "");
    XCloseDisplay(t.dpy);
    return 0;
}

static bool broken(const char *func, int number)
{
    const char *env = getenv("XTS_BREAK");
    if (!env || !*env)
        return false;
    char want[128];
    snprintf(want, sizeof want, "%s:%d", func, number);
    char *list = strdup(env);
    bool hit = false;
    for (char *tok = strtok(list, ", "); tok; tok = strtok(NULL, ", "))
        if (strcmp(tok, want) == 0)
            hit = true;
    free(list);
    return hit;
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

/* Runs one assertion; fills result and detail.  Returns false when the
 * server could not be reached at all (it died under an earlier one). */
static bool run_one(const char *func, const xts_assertion *a,
                    const char *display, double limit, int *result,
                    char *detail, size_t dsz)
{
    int fds[2];
    if (pipe(fds) != 0) {
        snprintf(detail, dsz, "pipe: %s", strerror(errno));
        *result = 2;
        return true;
    }
    fflush(NULL);
    pid_t pid = fork();
    if (pid < 0) {
        snprintf(detail, dsz, "fork: %s", strerror(errno));
        *result = 2;
        close(fds[0]);
        close(fds[1]);
        return true;
    }
    if (pid == 0) {
        close(fds[0]);
        alarm((unsigned)limit + 1); /* a backstop; the parent kills first */
        run_child(func, a, display, fds[1]);
        _exit(0);
    }
    close(fds[1]);
    char buf[4096];
    size_t len = 0;
    double deadline = now() + limit;
    bool timed_out = false;
    for (;;) {
        int left = (int)((deadline - now()) * 1000);
        if (left <= 0) {
            timed_out = true;
            break;
        }
        struct pollfd p = {.fd = fds[0], .events = POLLIN};
        int r = poll(&p, 1, left);
        if (r < 0 && errno == EINTR)
            continue;
        if (r <= 0) {
            timed_out = r == 0;
            break;
        }
        ssize_t got = read(fds[0], buf + len, sizeof buf - 1 - len);
        if (got <= 0)
            break;
        len += (size_t)got;
        if (len >= sizeof buf - 1)
            break;
    }
    close(fds[0]);
    buf[len] = 0;
    if (timed_out)
        kill(pid, SIGKILL);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR)
        ;
    if (timed_out) {
        *result = 1;
        snprintf(detail, dsz, "time limit of %.3g s exceeded (hang)", limit);
        return true;
    }
    if (WIFEXITED(status) && WEXITSTATUS(status) == XTS_EXIT_NODISPLAY)
        return false;
    /* The first report line wins: a PASS written after a FAIL cannot be. */
    char *nl = strchr(buf, '\n');
    if (nl)
        *nl = 0;
    char *tab = strchr(buf, '\t');
    if (!tab) {
        *result = 1;
        if (WIFSIGNALED(status))
            snprintf(detail, dsz, "client killed by signal %d (%s)",
                     WTERMSIG(status), strsignal(WTERMSIG(status)));
        else
            snprintf(detail, dsz, "client exited (status %d) without a result",
                     WIFEXITED(status) ? WEXITSTATUS(status) : -1);
        return true;
    }
    *tab = 0;
    *result = 1;
    for (int i = 0; i < 4; i++)
        if (strcmp(buf, result_names[i]) == 0)
            *result = i;
    snprintf(detail, dsz, "%s", tab + 1);
    if (*result == 0 && WIFSIGNALED(status)) {
        *result = 1;
        snprintf(detail, dsz, "client killed by signal %d after passing",
                 WTERMSIG(status));
    }
    return true;
}

static void usage(const char *func)
{
    fprintf(stderr,
            "usage: %s [-d display] [-j journal] [-t seconds] [-f first] "
            "[-l] [-s] [number...]\n",
            func);
    exit(2);
}

int xts_main(const char *func, const char *section, const xts_assertion *tab,
             int n, int argc, char **argv)
{
    const char *display = getenv("DISPLAY");
    const char *journal = NULL;
    double limit = 10;
    int first = 1;
    bool list = false;
    int opt;
    for (int i = 0; i < n; i++)
        if (tab[i].number != i + 1) {
            fprintf(stderr, "%s: table entry %d is numbered %d\n", func, i + 1,
                    tab[i].number);
            return 2;
        }
    while ((opt = getopt(argc, argv, "d:j:t:f:ls")) != -1) {
        switch (opt) {
        case 'd': display = optarg; break;
        case 'j': journal = optarg; break;
        case 't': limit = atof(optarg); break;
        case 'f': first = atoi(optarg); break;
        case 'l': list = true; break;
        case 's': printf("%s\n", section); return 0;
        default: usage(func);
        }
    }
    if (list) {
        for (int i = 0; i < n; i++)
            printf("%s\t%d\t%s%s\n", func, tab[i].number, tab[i].text,
                   tab[i].flags & XTS_ANY_DEPTH ? "\tany-depth" : "");
        return 0;
    }
    if (limit <= 0)
        limit = 10;
    bool *chosen = calloc((size_t)n + 1, 1);
    bool any = false;
    for (int i = optind; i < argc; i++) {
        int k = atoi(argv[i]);
        if (k < 1 || k > n) {
            fprintf(stderr, "%s: no assertion %s (1..%d)\n", func, argv[i], n);
            return 2;
        }
        chosen[k] = any = true;
    }
    FILE *jf = journal ? fopen(journal, "a") : stdout;
    if (!jf) {
        fprintf(stderr, "%s: cannot open journal %s\n", func, journal);
        return 2;
    }
    int counts[4] = {0};
    int rc = 0;
    for (int i = 0; i < n; i++) {
        const xts_assertion *a = &tab[i];
        if ((any && !chosen[a->number]) || a->number < first)
            continue;
        int result;
        char detail[1300];
        if (!run_one(func, a, display, limit, &result, detail, sizeof detail)) {
            /* The runner restarts the server and resumes here. */
            printf("XTS-SERVER-GONE %d\n", a->number);
            rc = 3;
            break;
        }
        if (broken(func, a->number)) {
            char d2[1300];
            snprintf(d2, sizeof d2,
                     "deliberately broken by XTS_BREAK: expectation inverted "
                     "(was %s%s%.1000s)",
                     result_names[result], *detail ? ": " : "", detail);
            memcpy(detail, d2, sizeof detail);
            result = result == 0 ? 1 : result == 1 ? 0 : result;
        }
        counts[result]++;
        for (char *c = detail; *c; c++)
            if (*c == '\t' || *c == '\n')
                *c = ' ';
        fprintf(jf, "%s\t%d\t%s\t%s%s%s\n", func, a->number,
                result_names[result], a->text, *detail ? "\t" : "", detail);
        fflush(jf);
        if (result != 0 && journal)
            printf("%s:%d %s: %s%s%s\n", func, a->number, result_names[result],
                   a->text, *detail ? " -- " : "", detail);
        if (result == 1 && rc == 0)
            rc = 1;
    }
    if (journal)
        fclose(jf);
    free(chosen);
    printf("XTS-COUNTS %s %d %d %d %d\n", func, counts[0], counts[1],
           counts[2], counts[3]);
    return rc;
}
