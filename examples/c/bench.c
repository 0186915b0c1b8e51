/*
 * The cost of a rope-step through the C ABI: umirope_step_all (every rope
 * checked whole) and umirope_step_all_unchecked (the frame loop's call) over
 * 1, 4 and 64 ropes of each benched variant, in ns a rope.
 *
 * Every rope is pendulum_wide.ron's: pivot A locked at (160, 20), B at 30
 * degrees from the vertical on a 100 px rope, gravity 0.25 px/frame^2, the
 * Arc solve, no points. The Rust figure beside it comes from the same ropes
 * stepped through the Rust API in the same way
 * (crates/umirope-ffi/examples/step_bench.rs); `make -C examples/c bench`
 * runs both.
 *
 *   bench                          the table (best of 7 runs per cell)
 *   bench count VARIANT ROPES FRAMES [unchecked]
 *                                  steps FRAMES frames and nothing else
 *                                  (for instruction counts under callgrind)
 *   bench variants                 the benched variants' numbers
 *   bench name VARIANT             a variant's name
 */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "umirope.h"

#define MAX_ROPES 64

static UmiropeRope ropes[MAX_ROPES];

/* The benched variants: each metric with the 256-entry reciprocal table
 * and one Newton-Raphson step (magnitude, rsqrt256+1, octagonal+lut256+1,
 * manhattan+lut256+1), the cheapest one
 * under 1 px of end error (rsqrt256 folded) and the cheapest of all
 * (manhattan+lut256+0). */
static const uint32_t variants[] = {
    UMIROPE_VARIANT_MAGNITUDE_NR1,       UMIROPE_VARIANT_RSQRT256_NR1, UMIROPE_VARIANT_RSQRT256_FOLDED,
    UMIROPE_VARIANT_OCTAGONAL_NR1,   UMIROPE_VARIANT_MANHATTAN_NR1, UMIROPE_VARIANT_MANHATTAN_NR0,
};
#define VARIANTS (sizeof variants / sizeof variants[0])

static void check(UmiropeStatus s, const char *what) {
    if (s != UMIROPE_STATUS_OK) {
        fprintf(stderr, "%s: %s\n", what, umirope_status_name(s));
        exit(1);
    }
}

static void setup(int n, uint32_t variant) {
    int i;
    for (i = 0; i < n; i++) {
        UmiropeRopeDesc d;
        UmiropeVec2 g;
        memset(&d, 0, sizeof d);
        d.a.pos.x = UMIROPE_FX_INT(160);
        d.a.pos.y = UMIROPE_FX_INT(20);
        d.a.locked = 1;
        d.b.pos.x = UMIROPE_FX_INT(210);
        d.b.pos.y = 6986264; /* 20 + 100 cos 30 deg = 106.6025404 px */
        d.length = UMIROPE_FX_INT(100);
        d.variant = variant;
        check(umirope_rope_init(&ropes[i], &d), "init");
        g.x = 0;
        g.y = 16384; /* 0.25 px/frame^2 */
        check(umirope_set_gravity(&ropes[i], g), "gravity");
        check(umirope_set_solve_arc(&ropes[i]), "arc");
    }
}

static double now_ns(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec * 1e9 + (double)t.tv_nsec;
}

typedef UmiropeStatus (*StepAll)(UmiropeRope *, size_t);

static void run(StepAll step_all, int n, long frames) {
    long f;
    for (f = 0; f < frames; f++) {
        check(step_all(ropes, (size_t)n), "step_all");
    }
}

/* Best of 7 runs of about 2M rope-steps each, ns a rope-step. */
static double bench(StepAll step_all, int n, uint32_t variant) {
    long frames = 2000000L / n;
    double best = 1e30;
    int rep;
    setup(n, variant);
    run(step_all, n, frames / 4);
    for (rep = 0; rep < 7; rep++) {
        double t0, dt;
        setup(n, variant);
        t0 = now_ns();
        run(step_all, n, frames);
        dt = (now_ns() - t0) / ((double)frames * n);
        if (dt < best) {
            best = dt;
        }
    }
    return best;
}

/* A variant's name as one word (its spaces as '-'), for the tables. */
static const char *word(uint32_t variant) {
    static char buf[64];
    const char *name = umirope_variant_name(variant);
    size_t i;
    if (name == NULL) {
        return "unknown";
    }
    for (i = 0; name[i] != '\0' && i + 1 < sizeof buf; i++) {
        buf[i] = name[i] == ' ' ? '-' : name[i];
    }
    buf[i] = '\0';
    return buf;
}

int main(int argc, char **argv) {
    static const int counts[] = {1, 4, 64};
    size_t m;
    int k;
    if ((argc == 5 || argc == 6) && strcmp(argv[1], "count") == 0) {
        int n = atoi(argv[3]);
        StepAll step_all = umirope_step_all;
        if (n < 1 || n > MAX_ROPES) {
            fprintf(stderr, "ropes in [1, %d]\n", MAX_ROPES);
            return 1;
        }
        if (argc == 6) {
            if (strcmp(argv[5], "unchecked") != 0) {
                fprintf(stderr, "the fifth argument is `unchecked` or nothing\n");
                return 1;
            }
            step_all = umirope_step_all_unchecked;
        }
        setup(n, (uint32_t)atoi(argv[2]));
        run(step_all, n, atol(argv[4]));
        return 0;
    }
    if (argc == 2 && strcmp(argv[1], "variants") == 0) {
        for (m = 0; m < VARIANTS; m++) {
            printf("%u\n", (unsigned)variants[m]);
        }
        return 0;
    }
    if (argc == 3 && strcmp(argv[1], "name") == 0) {
        printf("%s\n", word((uint32_t)atoi(argv[2])));
        return 0;
    }
    printf("# side variant ropes ns_per_rope_step\n");
    for (m = 0; m < VARIANTS; m++) {
        for (k = 0; k < 3; k++) {
            printf("c %s %d %.2f\n", word(variants[m]), counts[k], bench(umirope_step_all, counts[k], variants[m]));
            printf("c-unchecked %s %d %.2f\n", word(variants[m]), counts[k],
                   bench(umirope_step_all_unchecked, counts[k], variants[m]));
            fflush(stdout);
        }
    }
    return 0;
}
