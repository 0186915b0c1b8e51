/*
 * The C contract, checked from the header alone: a client written as a C
 * engine author would write it, one check per written promise of
 * umirope.h that a review found broken once (the C ABI's items of the
 * "every promise kept" issue). Each check prints one line,
 *
 *   ok   <name>
 *   FAIL <name>: <what>
 *
 * and the program exits non-zero if any failed. crates/umirope-ffi/tests/
 * c_contract.rs compiles it against the static library, runs it and
 * checks every name below printed "ok".
 */
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "umirope.h"

#define PX(n) UMIROPE_FX_INT(n)
/* The domain's edge, raw: |x| <= 2^30 - 1; +-2^30 (+-16384 px) is outside. */
#define EDGE ((int32_t)0x3FFFFFFF)

static int failures;
static const char *check_name;
static int check_failed;

static void begin(const char *name) {
    check_name = name;
    check_failed = 0;
}

static void fail(int line, const char *what) {
    if (!check_failed) {
        printf("FAIL %s: line %d: %s\n", check_name, line, what);
    }
    check_failed = 1;
}

static void end(void) {
    if (check_failed) {
        failures++;
    } else {
        printf("ok   %s\n", check_name);
    }
}

#define EXPECT(cond)                                                                 \
    do {                                                                             \
        if (!(cond)) fail(__LINE__, #cond);                                          \
    } while (0)

/* `call` returns `want`. */
#define EXPECT_STATUS(call, want)                                                    \
    do {                                                                             \
        UmiropeStatus got_ = (call);                                                 \
        if (got_ != (want)) {                                                        \
            char msg_[256];                                                          \
            snprintf(msg_, sizeof msg_, "%s gave %s, not %s", #call,                 \
                     umirope_status_name(got_), umirope_status_name(want));          \
            fail(__LINE__, msg_);                                                    \
        }                                                                            \
    } while (0)

/* `call` on `rope` returns `want` and leaves every byte of it as it was. */
#define REFUSED_UNCHANGED(rope, call, want)                                          \
    do {                                                                             \
        UmiropeRope before_;                                                         \
        memcpy(&before_, (rope), sizeof before_);                                    \
        EXPECT_STATUS(call, want);                                                   \
        if (memcmp(&before_, (rope), sizeof before_) != 0) {                         \
            fail(__LINE__, "a refused " #call " changed the rope");                  \
        }                                                                            \
    } while (0)

static UmiropeEnd end_at(int32_t x, int32_t y, uint8_t locked) {
    UmiropeEnd e;
    memset(&e, 0, sizeof e);
    e.pos.x = x;
    e.pos.y = y;
    e.locked = locked;
    return e;
}

static UmiropeRopeDesc desc_of(UmiropeEnd a, UmiropeEnd b, int32_t length, uint32_t variant) {
    UmiropeRopeDesc d;
    memset(&d, 0, sizeof d);
    d.a = a;
    d.b = b;
    d.length = length;
    d.variant = variant;
    return d;
}

/* A hook at (0, 0) and a free end 100 px to its right, rigid, gravity. */
static void pendulum(UmiropeRope *r, uint32_t variant) {
    UmiropeRopeDesc d = desc_of(end_at(0, 0, 1), end_at(PX(100), 0, 0), PX(100), variant);
    if (umirope_rope_init(r, &d) != UMIROPE_STATUS_OK) {
        printf("FAIL setup: the pendulum was refused\n");
        exit(1);
    }
    UmiropeVec2 g = {0, PX(1) / 4};
    (void)umirope_set_gravity(r, g);
    (void)umirope_set_solve_rigid(r);
}

/* ------------------------------------------------------------------------ */
/* The level the wrapping checks use: one box under and right of the hook. */

static const UmiropeBox level_boxes[] = {{{PX(60), PX(40)}, {PX(80), PX(60)}}};
#define LEVEL_WORDS 512
static uint64_t level_memory[LEVEL_WORDS];
static uint64_t level_memory2[LEVEL_WORDS];
static UmiropeScenery level;

static UmiropeSceneryDesc level_desc(void) {
    UmiropeSceneryDesc d;
    memset(&d, 0, sizeof d);
    d.boxes = level_boxes;
    d.box_count = 1;
    d.cell_log2 = 5;
    return d;
}

static void make_level(void) {
    UmiropeSceneryDesc d = level_desc();
    if (umirope_scenery_init(&level, &d, level_memory, LEVEL_WORDS) != UMIROPE_STATUS_OK) {
        printf("FAIL setup: the level was refused\n");
        exit(1);
    }
}

/* ------------------------------------------------------------------------ */
/* Item 1: the path limit, 32767 px in the variant's metric. */

static void path_limit(void) {
    UmiropeRope r, fresh;
    begin("path limit: init, ends at opposite corners of the domain, every variant");
    memset(&fresh, 0xA5, sizeof fresh);
    for (uint32_t v = 0; v < umirope_variant_count(); v++) {
        UmiropeRopeDesc d = desc_of(end_at(-EDGE, -EDGE, 1), end_at(EDGE, EDGE, 0), PX(100), v);
        memcpy(&r, &fresh, sizeof r);
        REFUSED_UNCHANGED(&r, umirope_rope_init(&r, &d), UMIROPE_STATUS_OUT_OF_RANGE);
    }
    end();

    begin("path limit: init, ends 32767 px apart accepted, 32767 px + 1 raw refused");
    {
        uint32_t exact[] = {UMIROPE_VARIANT_MAGNITUDE_NR1, UMIROPE_VARIANT_MANHATTAN_NR0, UMIROPE_VARIANT_OCTAGONAL_NR0};
        for (size_t k = 0; k < sizeof exact / sizeof exact[0]; k++) {
            UmiropeRopeDesc d = desc_of(end_at(-EDGE, 0, 1), end_at(-EDGE + PX(32767), 0, 0), PX(100), exact[k]);
            EXPECT_STATUS(umirope_rope_init(&r, &d), UMIROPE_STATUS_OK);
            UmiropeFx m = 0;
            EXPECT_STATUS(umirope_measured_length(&r, &m), UMIROPE_STATUS_OK);
            EXPECT(m == PX(32767));
            d.b.pos.x += 1;
            memcpy(&r, &fresh, sizeof r);
            REFUSED_UNCHANGED(&r, umirope_rope_init(&r, &d), UMIROPE_STATUS_OUT_OF_RANGE);
        }
    }
    end();

    begin("path limit: init in the variant's metric (Manhattan, ends at +-11000 px)");
    {
        UmiropeRopeDesc d =
            desc_of(end_at(PX(-11000), PX(-11000), 1), end_at(PX(11000), PX(11000), 0), PX(100), UMIROPE_VARIANT_MANHATTAN_NR0);
        memcpy(&r, &fresh, sizeof r);
        REFUSED_UNCHANGED(&r, umirope_rope_init(&r, &d), UMIROPE_STATUS_OUT_OF_RANGE);
        d.variant = UMIROPE_VARIANT_MAGNITUDE_NR1; /* 31113 px: in range */
        EXPECT_STATUS(umirope_rope_init(&r, &d), UMIROPE_STATUS_OK);
    }
    end();

    begin("path limit: set_variant re-measures the path");
    {
        UmiropeRopeDesc d =
            desc_of(end_at(PX(-11000), PX(-11000), 1), end_at(PX(11000), PX(11000), 0), PX(100), UMIROPE_VARIANT_MAGNITUDE_NR1);
        EXPECT_STATUS(umirope_rope_init(&r, &d), UMIROPE_STATUS_OK);
        REFUSED_UNCHANGED(&r, umirope_set_variant(&r, UMIROPE_VARIANT_MANHATTAN_NR0), UMIROPE_STATUS_OUT_OF_RANGE);
        REFUSED_UNCHANGED(&r, umirope_set_variant(&r, UMIROPE_VARIANT_MANHATTAN_NR1), UMIROPE_STATUS_OUT_OF_RANGE);
        uint32_t v = 99;
        EXPECT_STATUS(umirope_get_variant(&r, &v), UMIROPE_STATUS_OK);
        EXPECT(v == UMIROPE_VARIANT_MAGNITUDE_NR1);
        EXPECT_STATUS(umirope_set_variant(&r, UMIROPE_VARIANT_OCTAGONAL_NR0), UMIROPE_STATUS_OK);
    }
    end();

    begin("path limit: push_point");
    {
        UmiropeRopeDesc d =
            desc_of(end_at(PX(-16000), 0, 1), end_at(PX(-15900), 0, 0), PX(100), UMIROPE_VARIANT_MAGNITUDE_NR1);
        EXPECT_STATUS(umirope_rope_init(&r, &d), UMIROPE_STATUS_OK);
        UmiropeVec2 far = {PX(16000), 0}; /* 32000 + 31900 px */
        REFUSED_UNCHANGED(&r, umirope_push_point(&r, UMIROPE_SIDE_A, far), UMIROPE_STATUS_OUT_OF_RANGE);
        REFUSED_UNCHANGED(&r, umirope_push_point(&r, UMIROPE_SIDE_B, far), UMIROPE_STATUS_OUT_OF_RANGE);
        UmiropeVec2 near = {0, 0}; /* 16000 + 15900 px */
        EXPECT_STATUS(umirope_push_point(&r, UMIROPE_SIDE_B, near), UMIROPE_STATUS_OK);
        UmiropeFx m = 0;
        EXPECT_STATUS(umirope_measured_length(&r, &m), UMIROPE_STATUS_OK);
        EXPECT(m == PX(31900));
    }
    end();

    begin("path limit: set_end");
    {
        UmiropeRopeDesc d =
            desc_of(end_at(PX(-13500), PX(-13500), 1), end_at(PX(-13400), PX(-13500), 0), PX(100), UMIROPE_VARIANT_MAGNITUDE_NR1);
        EXPECT_STATUS(umirope_rope_init(&r, &d), UMIROPE_STATUS_OK);
        UmiropeEnd b = end_at(PX(13500), PX(13500), 0); /* 38184 px away */
        REFUSED_UNCHANGED(&r, umirope_set_end(&r, UMIROPE_SIDE_B, &b), UMIROPE_STATUS_OUT_OF_RANGE);
        b = end_at(PX(9000), PX(9000), 0); /* 31820 px */
        EXPECT_STATUS(umirope_set_end(&r, UMIROPE_SIDE_B, &b), UMIROPE_STATUS_OK);
    }
    end();
}

/* ------------------------------------------------------------------------ */
/* Item 2: the reel's limits must hold the set length. */

static void reel_limits(void) {
    UmiropeRope r;
    begin("set_reel: limits that leave out the set length are refused, as the header says");
    pendulum(&r, UMIROPE_VARIANT_MAGNITUDE_NR1);
    REFUSED_UNCHANGED(&r, umirope_set_reel(&r, PX(256), PX(40), PX(40)), UMIROPE_STATUS_OUT_OF_RANGE);
    REFUSED_UNCHANGED(&r, umirope_set_reel(&r, PX(1), PX(120), PX(200)), UMIROPE_STATUS_OUT_OF_RANGE);
    EXPECT_STATUS(umirope_set_reel(&r, PX(1), PX(100), PX(100)), UMIROPE_STATUS_OK);
    EXPECT_STATUS(umirope_set_reel(&r, PX(1), PX(40), PX(200)), UMIROPE_STATUS_OK);
    /* and set_length keeps inside them */
    REFUSED_UNCHANGED(&r, umirope_set_length(&r, PX(300)), UMIROPE_STATUS_OUT_OF_RANGE);
    REFUSED_UNCHANGED(&r, umirope_set_length(&r, PX(20)), UMIROPE_STATUS_OUT_OF_RANGE);
    EXPECT_STATUS(umirope_set_length(&r, PX(150)), UMIROPE_STATUS_OK);
    end();
}

/* ------------------------------------------------------------------------ */
/* Item 3: the split frame's order. */

static void split_order(void) {
    UmiropeRope r, whole;
    UmiropeEvent buf[8];
    UmiropeEvents ev = {buf, 8, 0, 0};
    UmiropeSolve arc = {UMIROPE_SOLVE_KIND_ARC, 0, 0, 0};
    UmiropeVec2 vel = {PX(1), 0};

    begin("split frame: wrap and constrain without an advance are refused");
    pendulum(&r, UMIROPE_VARIANT_RSQRT256_FOLDED);
    REFUSED_UNCHANGED(&r, umirope_wrap_sweep(&r, &level, &ev), UMIROPE_STATUS_OUT_OF_ORDER);
    REFUSED_UNCHANGED(&r, umirope_wrap_constrain(&r, &level, &ev), UMIROPE_STATUS_OUT_OF_ORDER);
    end();

    begin("split frame: a second advance, or a constrain before the wrap, is refused");
    EXPECT_STATUS(umirope_wrap_advance(&r), UMIROPE_STATUS_OK);
    REFUSED_UNCHANGED(&r, umirope_wrap_advance(&r), UMIROPE_STATUS_OUT_OF_ORDER);
    REFUSED_UNCHANGED(&r, umirope_wrap_constrain(&r, &level, &ev), UMIROPE_STATUS_OUT_OF_ORDER);
    end();

    begin("split frame: every other stepping call is refused while it is open");
    for (int phase = 0; phase < 2; phase++) {
        if (phase == 1) EXPECT_STATUS(umirope_wrap_sweep(&r, &level, &ev), UMIROPE_STATUS_OK);
        REFUSED_UNCHANGED(&r, umirope_step(&r), UMIROPE_STATUS_OUT_OF_ORDER);
        REFUSED_UNCHANGED(&r, umirope_advance(&r), UMIROPE_STATUS_OUT_OF_ORDER);
        REFUSED_UNCHANGED(&r, umirope_constrain(&r), UMIROPE_STATUS_OUT_OF_ORDER);
        REFUSED_UNCHANGED(&r, umirope_step_all(&r, 1), UMIROPE_STATUS_OUT_OF_ORDER);
        REFUSED_UNCHANGED(&r, umirope_step_all_unchecked(&r, 1), UMIROPE_STATUS_OUT_OF_ORDER);
        REFUSED_UNCHANGED(&r, umirope_wrap_step(&r, &level, &ev), UMIROPE_STATUS_OUT_OF_ORDER);
        REFUSED_UNCHANGED(&r, umirope_wrap_advance(&r), UMIROPE_STATUS_OUT_OF_ORDER);
        if (phase == 1) REFUSED_UNCHANGED(&r, umirope_wrap_sweep(&r, &level, &ev), UMIROPE_STATUS_OUT_OF_ORDER);
        EXPECT_STATUS(umirope_rope_check(&r), UMIROPE_STATUS_OK);
    }
    end();

    begin("split frame: set_substeps, throw and release are refused while it is open");
    REFUSED_UNCHANGED(&r, umirope_set_substeps(&r, 1), UMIROPE_STATUS_OUT_OF_ORDER);
    REFUSED_UNCHANGED(&r, umirope_throw(&r, UMIROPE_SIDE_B, vel, PX(100), arc), UMIROPE_STATUS_OUT_OF_ORDER);
    REFUSED_UNCHANGED(&r, umirope_release(&r, UMIROPE_SIDE_B, NULL), UMIROPE_STATUS_OUT_OF_ORDER);
    /* and the frame can be finished */
    EXPECT_STATUS(umirope_wrap_constrain(&r, &level, &ev), UMIROPE_STATUS_OK);
    EXPECT_STATUS(umirope_set_substeps(&r, 1), UMIROPE_STATUS_OK);
    EXPECT_STATUS(umirope_set_substeps(&r, 0), UMIROPE_STATUS_OK);
    end();

    begin("split frame: advance, wrap, constrain is wrap_step bit for bit, and a snapshot mid-frame resumes it");
    pendulum(&r, UMIROPE_VARIANT_RSQRT256_FOLDED);
    (void)umirope_set_solve_arc(&r);
    memcpy(&whole, &r, sizeof r);
    for (int f = 0; f < 120; f++) {
        UmiropeRope snap;
        ev.count = 0;
        EXPECT_STATUS(umirope_wrap_step(&whole, &level, &ev), UMIROPE_STATUS_OK);
        ev.count = 0;
        EXPECT_STATUS(umirope_wrap_advance(&r), UMIROPE_STATUS_OK);
        memcpy(&snap, &r, sizeof r);
        EXPECT_STATUS(umirope_wrap_sweep(&r, &level, &ev), UMIROPE_STATUS_OK);
        memcpy(&r, &snap, sizeof r); /* restored midway: the frame goes on from there */
        ev.count = 0;
        EXPECT_STATUS(umirope_wrap_sweep(&r, &level, &ev), UMIROPE_STATUS_OK);
        EXPECT_STATUS(umirope_wrap_constrain(&r, &level, &ev), UMIROPE_STATUS_OK);
        EXPECT(memcmp(&r, &whole, sizeof r) == 0);
    }
    end();
}

/* ------------------------------------------------------------------------ */
/* Item 4: one push an end a frame, within [-64, 64] px/frame^2. */

static void push_once(void) {
    UmiropeRope r, ref;
    UmiropeVec2 full = {PX(64), 0}, small = {PX(1), 0}, zero = {0, 0};
    begin("push: a second push of an end in one frame is refused; the frame takes one");
    pendulum(&r, UMIROPE_VARIANT_MAGNITUDE_NR1);
    EXPECT_STATUS(umirope_set_locked(&r, UMIROPE_SIDE_A, 0), UMIROPE_STATUS_OK);
    EXPECT_STATUS(umirope_push(&r, UMIROPE_SIDE_B, full), UMIROPE_STATUS_OK);
    REFUSED_UNCHANGED(&r, umirope_push(&r, UMIROPE_SIDE_B, full), UMIROPE_STATUS_OUT_OF_RANGE);
    REFUSED_UNCHANGED(&r, umirope_push(&r, UMIROPE_SIDE_B, small), UMIROPE_STATUS_OUT_OF_RANGE);
    REFUSED_UNCHANGED(&r, umirope_pump(&r, UMIROPE_SIDE_B, 1, PX(8), NULL), UMIROPE_STATUS_OUT_OF_RANGE);
    /* a zero push changes nothing and is accepted */
    {
        UmiropeRope before;
        memcpy(&before, &r, sizeof r);
        EXPECT_STATUS(umirope_push(&r, UMIROPE_SIDE_B, zero), UMIROPE_STATUS_OK);
        EXPECT(memcmp(&before, &r, sizeof r) == 0);
    }
    /* the other end has its own push */
    EXPECT_STATUS(umirope_push(&r, UMIROPE_SIDE_A, small), UMIROPE_STATUS_OK);
    end();

    begin("push: every frame call takes the frame's pushes (wrap_step, step, step_all_unchecked, wrap_advance)");
    for (int way = 0; way < 4; way++) {
        UmiropeEvents none = {NULL, 0, 0, 0};
        pendulum(&r, UMIROPE_VARIANT_MAGNITUDE_NR1);
        EXPECT_STATUS(umirope_push(&r, UMIROPE_SIDE_B, small), UMIROPE_STATUS_OK);
        switch (way) {
        case 0: EXPECT_STATUS(umirope_wrap_step(&r, &level, &none), UMIROPE_STATUS_OK); break;
        case 1: EXPECT_STATUS(umirope_step(&r), UMIROPE_STATUS_OK); break;
        case 2: EXPECT_STATUS(umirope_step_all_unchecked(&r, 1), UMIROPE_STATUS_OK); break;
        default: EXPECT_STATUS(umirope_wrap_advance(&r), UMIROPE_STATUS_OK); break;
        }
        EXPECT_STATUS(umirope_push(&r, UMIROPE_SIDE_B, small), UMIROPE_STATUS_OK);
        if (way == 3) {
            /* pushed mid-frame: for the next frame; the wrap and constrain keep it */
            EXPECT_STATUS(umirope_wrap_sweep(&r, &level, &none), UMIROPE_STATUS_OK);
            EXPECT_STATUS(umirope_wrap_constrain(&r, &level, &none), UMIROPE_STATUS_OK);
            REFUSED_UNCHANGED(&r, umirope_push(&r, UMIROPE_SIDE_B, small), UMIROPE_STATUS_OUT_OF_RANGE);
        }
    }
    end();

    begin("push: the frame's velocity change is the one push, not the sum");
    pendulum(&r, UMIROPE_VARIANT_MAGNITUDE_NR1);
    (void)umirope_clear_effects(&r, UMIROPE_EFFECT_SOLVE);
    memcpy(&ref, &r, sizeof r);
    EXPECT_STATUS(umirope_push(&r, UMIROPE_SIDE_B, full), UMIROPE_STATUS_OK);
    (void)umirope_push(&r, UMIROPE_SIDE_B, full);
    EXPECT_STATUS(umirope_step(&r), UMIROPE_STATUS_OK);
    {
        UmiropeVec2 g = {PX(64), PX(1) / 4};
        (void)umirope_set_gravity(&ref, g);
        EXPECT_STATUS(umirope_step(&ref), UMIROPE_STATUS_OK);
        UmiropeEnd a, b;
        EXPECT_STATUS(umirope_get_end(&r, UMIROPE_SIDE_B, &a), UMIROPE_STATUS_OK);
        EXPECT_STATUS(umirope_get_end(&ref, UMIROPE_SIDE_B, &b), UMIROPE_STATUS_OK);
        EXPECT(a.vel.x == PX(64) && a.vel.x == b.vel.x && a.pos.x == b.pos.x);
    }
    end();
}

/* ------------------------------------------------------------------------ */
/* Item 5: a damaged scenery is refused, never read. */

static void damaged_scenery(void) {
    UmiropeRope r, base;
    UmiropeEvent buf[8];
    begin("scenery: every single-bit flip of a UmiropeScenery is refused by every call, and the rope is unchanged");
    pendulum(&base, UMIROPE_VARIANT_MAGNITUDE_NR1);
    size_t refused = 0, bits = sizeof(UmiropeScenery) * 8;
    for (size_t bit = 0; bit < bits; bit++) {
        UmiropeScenery bad;
        memcpy(&bad, &level, sizeof bad);
        ((unsigned char *)&bad)[bit / 8] ^= (unsigned char)(1u << (bit % 8));
        UmiropeEvents ev = {buf, 8, 0, 0};
        memcpy(&r, &base, sizeof r);
        UmiropeStatus s = umirope_wrap_step(&r, &bad, &ev);
        UmiropeStatus want = bit < 64 ? UMIROPE_STATUS_NOT_INITIALIZED : UMIROPE_STATUS_CORRUPT;
        size_t n = 0;
        UmiropeCorner c;
        if (s == want && umirope_scenery_corner_count(&bad, &n) == want && umirope_scenery_corner(&bad, 0, &c) == want &&
            memcmp(&r, &base, sizeof r) == 0 && ev.count == 0) {
            refused++;
        } else if (!check_failed) {
            char msg[128];
            snprintf(msg, sizeof msg, "bit %zu: wrap_step gave %s", bit, umirope_status_name(s));
            fail(__LINE__, msg);
        }
    }
    EXPECT(refused == bits);
    /* the undamaged scenery, and a copy of it elsewhere, still work */
    {
        UmiropeScenery copy;
        UmiropeEvents ev = {buf, 8, 0, 0};
        memcpy(&copy, &level, sizeof copy);
        EXPECT_STATUS(umirope_wrap_step(&r, &copy, &ev), UMIROPE_STATUS_OK);
        EXPECT_STATUS(umirope_wrap_step(&r, &level, &ev), UMIROPE_STATUS_OK);
    }
    end();
}

/* ------------------------------------------------------------------------ */
/* Item 6: a scenery's bytes are a function of its level. */

/* Leaves `fill` on the stack below the caller's frame. */
static void __attribute__((noinline)) scribble(unsigned char fill) {
    volatile unsigned char junk[4096];
    for (size_t i = 0; i < sizeof junk; i++) junk[i] = fill;
}

static UmiropeStatus __attribute__((noinline)) init_after(unsigned char fill, UmiropeScenery *s, uint64_t *mem) {
    UmiropeSceneryDesc d = level_desc();
    scribble(fill);
    return umirope_scenery_init(s, &d, mem, LEVEL_WORDS);
}

static void canonical_scenery(void) {
    UmiropeScenery a, b;
    begin("scenery: two made from one level are equal bytewise, whatever the memory held before");
    memset(&a, 0x00, sizeof a);
    memset(&b, 0xFF, sizeof b);
    memset(level_memory2, 0xFF, sizeof level_memory2);
    EXPECT_STATUS(init_after(0x00, &a, level_memory), UMIROPE_STATUS_OK);
    EXPECT_STATUS(init_after(0xFF, &b, level_memory2), UMIROPE_STATUS_OK);
    /* the scenery holds the memory's address: compare b made over the same memory */
    {
        UmiropeScenery c;
        memset(&c, 0x5A, sizeof c);
        EXPECT_STATUS(init_after(0x5A, &c, level_memory), UMIROPE_STATUS_OK);
        EXPECT(memcmp(&a, &c, sizeof a) == 0);
        for (size_t i = 0; i < sizeof a; i++) {
            if (((unsigned char *)&a)[i] != ((unsigned char *)&c)[i]) {
                char msg[64];
                snprintf(msg, sizeof msg, "byte %zu differs", i);
                fail(__LINE__, msg);
                break;
            }
        }
    }
    {
        /* the words it takes (the rest of the buffer it does not write) */
        UmiropeSceneryDesc d = level_desc();
        UmiropeScenerySizes sz;
        EXPECT_STATUS(umirope_scenery_sizes(&d, &sz), UMIROPE_STATUS_OK);
        EXPECT(sz.words > 0 && sz.words <= LEVEL_WORDS);
        EXPECT(memcmp(level_memory, level_memory2, sz.words * sizeof(uint64_t)) == 0);
    }
    make_level();
    end();
}

/* ------------------------------------------------------------------------ */
/* Item 7: what the header says, it says once. */

static void domain_edge(void) {
    UmiropeRope r;
    begin("domain: |x| <= 16384 - 2^-16 px; -16384 px itself is outside, for ropes and for shapes");
    {
        UmiropeRopeDesc d = desc_of(end_at(-EDGE, 0, 1), end_at(-EDGE + PX(100), 0, 0), PX(100), UMIROPE_VARIANT_MAGNITUDE_NR1);
        EXPECT_STATUS(umirope_rope_init(&r, &d), UMIROPE_STATUS_OK);
        d.a.pos.x = -EDGE - 1;
        REFUSED_UNCHANGED(&r, umirope_rope_init(&r, &d), UMIROPE_STATUS_OUT_OF_RANGE);
    }
    {
        UmiropeBox box = {{-EDGE, 0}, {PX(10), PX(10)}};
        UmiropeSceneryDesc d;
        memset(&d, 0, sizeof d);
        d.boxes = &box;
        d.box_count = 1;
        d.cell_log2 = 12;
        UmiropeSceneryReport rep;
        EXPECT_STATUS(umirope_scenery_check(&d, 1u << 20, &rep), UMIROPE_STATUS_OK);
        EXPECT(rep.status == UMIROPE_STATUS_OK);
        box.min.x = -EDGE - 1;
        EXPECT_STATUS(umirope_scenery_check(&d, 1u << 20, &rep), UMIROPE_STATUS_OK);
        EXPECT(rep.status == UMIROPE_STATUS_INVALID_SHAPE && rep.problem == UMIROPE_SHAPE_PROBLEM_OUTSIDE_DOMAIN);
        box.min.x = 0;
        box.max.x = EDGE + 1;
        EXPECT_STATUS(umirope_scenery_check(&d, 1u << 20, &rep), UMIROPE_STATUS_OK);
        EXPECT(rep.status == UMIROPE_STATUS_INVALID_SHAPE && rep.problem == UMIROPE_SHAPE_PROBLEM_OUTSIDE_DOMAIN);
    }
    end();
}

static void null_events(void) {
    UmiropeRope r;
    begin("events: a null array with capacity 0 takes none (all dropped); with capacity > 0 it is NULL_POINTER");
    pendulum(&r, UMIROPE_VARIANT_MAGNITUDE_NR1);
    {
        UmiropeEvents ev = {NULL, 1, 0, 0};
        REFUSED_UNCHANGED(&r, umirope_wrap_step(&r, &level, &ev), UMIROPE_STATUS_NULL_POINTER);
        EXPECT(ev.events == NULL && ev.capacity == 1 && ev.count == 0 && ev.dropped == 0);
        EXPECT_STATUS(umirope_wrap_advance(&r), UMIROPE_STATUS_OK);
        REFUSED_UNCHANGED(&r, umirope_wrap_sweep(&r, &level, &ev), UMIROPE_STATUS_NULL_POINTER);
        EXPECT_STATUS(umirope_wrap_sweep(&r, &level, NULL), UMIROPE_STATUS_OK);
        EXPECT_STATUS(umirope_wrap_constrain(&r, &level, NULL), UMIROPE_STATUS_OK);
    }
    {
        /* a swing round the box wraps: with no array, the events are counted dropped */
        UmiropeEvents ev = {NULL, 0, 0, 0};
        for (int f = 0; f < 120; f++) EXPECT_STATUS(umirope_wrap_step(&r, &level, &ev), UMIROPE_STATUS_OK);
        EXPECT(ev.count == 0 && ev.dropped > 0);
    }
    end();
}

static void corner_order(void) {
    /* a regular-ish hexagon, clockwise on screen (+y down) */
    static const UmiropeVec2 cw[6] = {{PX(20), PX(0)},  {PX(40), PX(10)}, {PX(40), PX(30)},
                                      {PX(20), PX(40)}, {PX(0), PX(30)},  {PX(0), PX(10)}};
    UmiropeVec2 ccw[6];
    for (int k = 0; k < 6; k++) ccw[k] = cw[5 - k];
    static const UmiropeBox box = {{PX(100), PX(100)}, {PX(120), PX(110)}};
    static uint64_t mem[512];
    begin("corners: a box's from min clockwise on screen; a polygon's clockwise on screen, from v0 if stored so, else from its last vertex");
    for (int way = 0; way < 2; way++) {
        UmiropePolygon g = {way == 0 ? cw : ccw, 6};
        UmiropeSceneryDesc d;
        UmiropeScenery s;
        memset(&d, 0, sizeof d);
        d.boxes = &box;
        d.box_count = 1;
        d.polygons = &g;
        d.polygon_count = 1;
        d.cell_log2 = 5;
        EXPECT_STATUS(umirope_scenery_init(&s, &d, mem, 512), UMIROPE_STATUS_OK);
        size_t n = 0;
        EXPECT_STATUS(umirope_scenery_corner_count(&s, &n), UMIROPE_STATUS_OK);
        EXPECT(n == 10);
        UmiropeVec2 box_want[4] = {box.min, {box.max.x, box.min.y}, box.max, {box.min.x, box.max.y}};
        for (uint32_t id = 0; id < 10; id++) {
            UmiropeCorner c;
            EXPECT_STATUS(umirope_scenery_corner(&s, id, &c), UMIROPE_STATUS_OK);
            /* the stored vertex this corner is */
            UmiropeVec2 want = id < 4 ? box_want[id] : (way == 0 ? cw[id - 4] : ccw[5 - (id - 4)]);
            EXPECT(c.pos.x == want.x && c.pos.y == want.y && c.shape == (id < 4 ? 0u : 1u) && c.solid == 1);
        }
    }
    end();
}

/* ------------------------------------------------------------------------ */
/* Item 8: what a refused wrap leaves. */

static int segment_meets_box(UmiropeVec2 p, UmiropeVec2 q, const UmiropeBox *b) {
    /* sampled along the segment: a point strictly inside the box */
    for (int k = 1; k < 256; k++) {
        int64_t x = p.x + ((int64_t)(q.x - p.x) * k) / 256;
        int64_t y = p.y + ((int64_t)(q.y - p.y) * k) / 256;
        if (x > b->min.x && x < b->max.x && y > b->min.y && y < b->max.y) return 1;
    }
    return 0;
}

static void refused_wrap(void) {
    UmiropeRope r;
    UmiropeEvent buf[16];
    begin("refused wrap: one REFUSED event; the rope then lies through the solid, no collision, no event, until it swings back");
    pendulum(&r, UMIROPE_VARIANT_MAGNITUDE_NR1);
    /* fill the deque with pins along the hook's line, the last at (16, 0) */
    for (int k = 1; k <= UMIROPE_CAPACITY; k++) {
        UmiropeVec2 p = {PX(k), 0};
        EXPECT_STATUS(umirope_push_point(&r, UMIROPE_SIDE_B, p), UMIROPE_STATUS_OK);
    }
    int refused_at = -1, later_events = 0, through = 0;
    for (int f = 0; f < 400; f++) {
        UmiropeEvents ev = {buf, 16, 0, 0};
        EXPECT_STATUS(umirope_wrap_step(&r, &level, &ev), UMIROPE_STATUS_OK);
        size_t n = 0;
        UmiropeVec2 pin = {0, 0};
        UmiropeEnd b;
        EXPECT_STATUS(umirope_point_count(&r, &n), UMIROPE_STATUS_OK);
        EXPECT(n == UMIROPE_CAPACITY);
        EXPECT_STATUS(umirope_get_point(&r, UMIROPE_CAPACITY - 1, &pin), UMIROPE_STATUS_OK);
        EXPECT_STATUS(umirope_get_end(&r, UMIROPE_SIDE_B, &b), UMIROPE_STATUS_OK);
        int inside = segment_meets_box(pin, b.pos, &level_boxes[0]);
        if (refused_at >= 0 && !inside) break; /* swung back out */
        for (size_t i = 0; i < ev.count; i++) {
            if (buf[i].kind == UMIROPE_EVENT_KIND_REFUSED && refused_at < 0) {
                refused_at = f;
                EXPECT(buf[i].status == UMIROPE_STATUS_FULL && buf[i].side == UMIROPE_SIDE_B);
            } else {
                later_events++;
            }
        }
        if (refused_at >= 0 && f > refused_at) through++;
    }
    printf("     (refused at frame %d; through the box for %d frames after)\n", refused_at, through);
    EXPECT(refused_at >= 0);
    EXPECT(through > 0);
    EXPECT(later_events == 0);
    end();
}

/* ------------------------------------------------------------------------ */
/* The wrapping frame's cache beside the rope: a cache, not state. */

/* One frame of `r` with and without `cache` (split or whole): the two give
 * the same status, rope bytes and events; returns the events' count. */
static size_t cached_frame(UmiropeRope *r, UmiropeWrapCache *cache, int split, const UmiropeScenery *s) {
    UmiropeRope plain;
    UmiropeEvent a[16], b[16];
    UmiropeEvents ea = {a, 16, 0, 0}, eb = {b, 16, 0, 0};
    memcpy(&plain, r, sizeof plain);
    if (split) {
        EXPECT_STATUS(umirope_wrap_advance(&plain), UMIROPE_STATUS_OK);
        EXPECT_STATUS(umirope_wrap_sweep(&plain, s, &ea), UMIROPE_STATUS_OK);
        EXPECT_STATUS(umirope_wrap_constrain(&plain, s, &ea), UMIROPE_STATUS_OK);
        EXPECT_STATUS(umirope_wrap_advance(r), UMIROPE_STATUS_OK);
        EXPECT_STATUS(umirope_wrap_sweep_cached(r, s, cache, &eb), UMIROPE_STATUS_OK);
        EXPECT_STATUS(umirope_wrap_constrain_cached(r, s, cache, &eb), UMIROPE_STATUS_OK);
    } else {
        EXPECT_STATUS(umirope_wrap_step(&plain, s, &ea), UMIROPE_STATUS_OK);
        EXPECT_STATUS(umirope_wrap_step_cached(r, s, cache, &eb), UMIROPE_STATUS_OK);
    }
    EXPECT(memcmp(&plain, r, sizeof plain) == 0);
    EXPECT(ea.count == eb.count && ea.dropped == eb.dropped);
    EXPECT(memcmp(a, b, ea.count * sizeof a[0]) == 0);
    return eb.count;
}

/* A lure swinging round the level's box from the hook: `variant`, Arc or
 * Rigid, the free end thrown sideways. */
static void swinging(UmiropeRope *r, uint32_t variant, int arc) {
    pendulum(r, variant);
    UmiropeEnd b = end_at(PX(100), 0, 0);
    b.vel.x = PX(1);
    b.vel.y = PX(2);
    EXPECT_STATUS(umirope_set_end(r, UMIROPE_SIDE_B, &b), UMIROPE_STATUS_OK);
    if (arc) (void)umirope_set_solve_arc(r);
}

/* A field of 6 x 6 px boxes, 32 px apart, round the hook's swing. */
#define FIELD_MAX 64
#define FIELD_WORDS 8192
static UmiropeBox field_boxes[FIELD_MAX];
static uint64_t field_memory[FIELD_WORDS];

static void wrap_cache(void) {
    static const uint32_t variants[] = {UMIROPE_VARIANT_MAGNITUDE_NR1, UMIROPE_VARIANT_RSQRT256_FOLDED,
                                        UMIROPE_VARIANT_MANHATTAN_NR1};
    UmiropeScenery field;
    UmiropeSceneryDesc d = level_desc();
    size_t n = 0;
    for (int y = 20; y <= 116; y += 32) {
        for (int x = -116; x <= 116; x += 32) {
            UmiropeBox b = {{PX(x), PX(y)}, {PX(x + 6), PX(y + 6)}};
            if (n < FIELD_MAX) field_boxes[n++] = b;
        }
    }
    d.boxes = field_boxes;
    d.box_count = n;
    if (umirope_scenery_init(&field, &d, field_memory, FIELD_WORDS) != UMIROPE_STATUS_OK) {
        printf("FAIL setup: the field was refused\n");
        exit(1);
    }
    const UmiropeScenery *other = &level;

    begin("cache: wrap_step_cached and the split frame's cached calls are the uncached ones bit for bit, "
          "whatever cache they are given (zeroed, another rope's, another scenery's, stale, null)");
    size_t events = 0;
    for (int k = 0; k < 3; k++) {
        for (int arc = 0; arc < 2; arc++) {
            UmiropeRope r, q;
            UmiropeWrapCache cache, shared, stale;
            memset(&cache, 0, sizeof cache);
            memset(&shared, 0, sizeof shared);
            swinging(&r, variants[k], arc);
            swinging(&q, variants[(k + 1) % 3], !arc);
            for (int f = 0; f < 600; f++) {
                if (f == 200) memcpy(&stale, &cache, sizeof stale);
                const UmiropeScenery *s = (f / 150) % 4 == 3 ? other : &field; /* the scenery changes */
                UmiropeWrapCache *c = f % 97 == 0 ? NULL : (f > 400 && f % 5 == 0) ? &stale : &cache;
                events += cached_frame(&r, c, f % 3 == 0, s);
                /* two ropes of other variants share one cache */
                events += cached_frame(&q, &shared, 0, s);
                events += cached_frame(&r, &shared, 0, s);
            }
        }
    }
    printf("     (%zu wrap events)\n", events);
    EXPECT(events > 100);
    end();

    begin("cache: every single-bit flip of a UmiropeWrapCache, and caches of any byte, give the uncached frame");
    {
        UmiropeRope r;
        UmiropeWrapCache cache;
        memset(&cache, 0, sizeof cache);
        swinging(&r, UMIROPE_VARIANT_MAGNITUDE_NR1, 1);
        int frames = 0;
        for (int f = 0; f < 400; f++) {
            (void)cached_frame(&r, &cache, 0, &field);
            if (f % 40 != 39) continue;
            frames++;
            for (size_t bit = 0; bit < sizeof cache * 8; bit++) {
                UmiropeRope x;
                UmiropeWrapCache flipped;
                memcpy(&x, &r, sizeof x);
                memcpy(&flipped, &cache, sizeof flipped);
                ((unsigned char *)&flipped)[bit / 8] ^= (unsigned char)(1u << (bit % 8));
                (void)cached_frame(&x, &flipped, 0, &field);
            }
            for (int fill = 0; fill < 256; fill += 17) {
                UmiropeRope x;
                UmiropeWrapCache junk;
                memcpy(&x, &r, sizeof x);
                memset(&junk, fill, sizeof junk);
                (void)cached_frame(&x, &junk, 1, &field);
            }
        }
        EXPECT(frames == 10);
    }
    end();

    begin("cache: a refused cached call changes neither the rope nor the cache; a misaligned cache is MISALIGNED");
    {
        UmiropeRope r;
        UmiropeWrapCache cache, before;
        static uint64_t words[UMIROPE_WRAP_CACHE_WORDS + 1];
        UmiropeEvent buf[4];
        UmiropeEvents ev = {buf, 4, 0, 0};
        memset(&cache, 0, sizeof cache);
        swinging(&r, UMIROPE_VARIANT_MAGNITUDE_NR1, 0);
        for (int f = 0; f < 50; f++) (void)cached_frame(&r, &cache, 0, &level);
        memcpy(&before, &cache, sizeof before);
        REFUSED_UNCHANGED(&r, umirope_wrap_sweep_cached(&r, &level, &cache, &ev), UMIROPE_STATUS_OUT_OF_ORDER);
        REFUSED_UNCHANGED(&r, umirope_wrap_constrain_cached(&r, &level, &cache, &ev), UMIROPE_STATUS_OUT_OF_ORDER);
        REFUSED_UNCHANGED(&r, umirope_wrap_step_cached(&r, NULL, &cache, &ev), UMIROPE_STATUS_NULL_POINTER);
        UmiropeWrapCache *odd = (UmiropeWrapCache *)(void *)((unsigned char *)words + 4);
        REFUSED_UNCHANGED(&r, umirope_wrap_step_cached(&r, &level, odd, &ev), UMIROPE_STATUS_MISALIGNED);
        EXPECT(memcmp(&before, &cache, sizeof cache) == 0);
        EXPECT(ev.count == 0);
    }
    end();
}

/* ------------------------------------------------------------------------ */
/* The unchecked wrapping frame: the checked one's results on ropes the
 * library writes, the checked one's refusals, and no crash on any bytes. */

/* One frame of `r` through wrap_step_unchecked and of `q` through
 * wrap_step_cached (each with its own cache): the same status, rope bytes
 * and events. */
static void unchecked_frame(UmiropeRope *r, UmiropeWrapCache *rc, UmiropeRope *q, UmiropeWrapCache *qc,
                            const UmiropeScenery *s) {
    UmiropeEvent a[16], b[16];
    UmiropeEvents ea = {a, 16, 0, 0}, eb = {b, 16, 0, 0};
    UmiropeStatus sr = umirope_wrap_step_unchecked(r, s, rc, &ea);
    UmiropeStatus sq = umirope_wrap_step_cached(q, s, qc, &eb);
    EXPECT(sr == sq);
    EXPECT(memcmp(r, q, sizeof *r) == 0);
    EXPECT(ea.count == eb.count && ea.dropped == eb.dropped);
    EXPECT(memcmp(a, b, ea.count * sizeof a[0]) == 0);
}

static uint32_t lcg_state = 12345;
static uint32_t lcg(void) {
    lcg_state = lcg_state * 1664525u + 1013904223u;
    return lcg_state >> 8;
}

/* `umirope_wrap_step_unchecked` on the bytes of `r` and `c` (copies): it
 * returns; a refusal is one the checked call gives for those bytes too,
 * and changes nothing. Returns 1 if it stepped the rope. */
static int unchecked_on(const UmiropeRope *r, const UmiropeWrapCache *c, const UmiropeScenery *s) {
    UmiropeRope x, y, before;
    UmiropeWrapCache cx, cy, cbefore;
    UmiropeEvent buf[8];
    UmiropeEvents ev = {buf, 8, 0, 0};
    memcpy(&x, r, sizeof x);
    memcpy(&y, r, sizeof y);
    memcpy(&before, r, sizeof before);
    memcpy(&cx, c, sizeof cx);
    memcpy(&cy, c, sizeof cy);
    memcpy(&cbefore, c, sizeof cbefore);
    UmiropeStatus got = umirope_wrap_step_unchecked(&x, s, &cx, &ev);
    if (got == UMIROPE_STATUS_OK) return 1;
    UmiropeEvents ev2 = {buf, 8, 0, 0};
    EXPECT(got == umirope_wrap_step_cached(&y, s, &cy, &ev2));
    EXPECT(memcmp(&x, &before, sizeof x) == 0);
    EXPECT(memcmp(&cx, &cbefore, sizeof cx) == 0);
    EXPECT(ev.count == 0 && ev.dropped == 0);
    return 0;
}

static uint64_t unchecked_memory[FIELD_WORDS];

static void wrap_unchecked(void) {
    static const uint32_t variants[] = {UMIROPE_VARIANT_MAGNITUDE_NR1, UMIROPE_VARIANT_RSQRT256_FOLDED,
                                        UMIROPE_VARIANT_MANHATTAN_NR1};
    UmiropeScenery field;
    UmiropeSceneryDesc d = level_desc();
    size_t n = 0;
    for (int y = 20; y <= 116; y += 32) {
        for (int x = -116; x <= 116; x += 32) {
            UmiropeBox b = {{PX(x), PX(y)}, {PX(x + 6), PX(y + 6)}};
            if (n < FIELD_MAX) field_boxes[n++] = b;
        }
    }
    d.boxes = field_boxes;
    d.box_count = n;
    if (umirope_scenery_init(&field, &d, unchecked_memory, FIELD_WORDS) != UMIROPE_STATUS_OK) {
        printf("FAIL setup: the field was refused\n");
        exit(1);
    }

    begin("unchecked wrap: wrap_step_unchecked is wrap_step_cached bit for bit on ropes the library writes "
          "(three variants, Rigid and Arc, every end collision, a release and a throw, sceneries changing, "
          "caches kept, shared or mixed with checked calls)");
    {
        size_t events = 0;
        UmiropeSolve arc = {UMIROPE_SOLVE_KIND_ARC, 0, 0, 0};
        UmiropeVec2 throw_vel = {PX(2), -PX(1)};
        for (int k = 0; k < 3; k++) {
            for (uint32_t mode = 0; mode < 4; mode++) {
                UmiropeRope r, q, m, p;
                UmiropeWrapCache rc, qc, mc;
                memset(&rc, 0, sizeof rc);
                memset(&qc, 0, sizeof qc);
                memset(&mc, 0, sizeof mc);
                swinging(&r, variants[k], (int)(mode & 1));
                EXPECT_STATUS(umirope_set_end_collision(&r, mode), UMIROPE_STATUS_OK);
                memcpy(&q, &r, sizeof q);
                memcpy(&m, &r, sizeof m);
                memcpy(&p, &r, sizeof p);
                for (int f = 0; f < 500; f++) {
                    const UmiropeScenery *s = (f / 125) % 4 == 3 ? &level : &field;
                    if (f == 250) {
                        EXPECT_STATUS(umirope_release(&r, UMIROPE_SIDE_B, NULL), UMIROPE_STATUS_OK);
                        EXPECT_STATUS(umirope_release(&q, UMIROPE_SIDE_B, NULL), UMIROPE_STATUS_OK);
                        EXPECT_STATUS(umirope_release(&m, UMIROPE_SIDE_B, NULL), UMIROPE_STATUS_OK);
                        EXPECT_STATUS(umirope_release(&p, UMIROPE_SIDE_B, NULL), UMIROPE_STATUS_OK);
                    }
                    if (f == 300) {
                        UmiropeStatus a = umirope_throw(&r, UMIROPE_SIDE_B, throw_vel, PX(90), arc);
                        EXPECT(a == umirope_throw(&q, UMIROPE_SIDE_B, throw_vel, PX(90), arc));
                        EXPECT(a == umirope_throw(&m, UMIROPE_SIDE_B, throw_vel, PX(90), arc));
                        EXPECT(a == umirope_throw(&p, UMIROPE_SIDE_B, throw_vel, PX(90), arc));
                    }
                    UmiropeEvent buf[16];
                    UmiropeEvents ev = {buf, 16, 0, 0};
                    /* r unchecked, q checked, each with its own cache */
                    unchecked_frame(&r, &rc, &q, &qc, s);
                    /* m alternates the two on one cache; p has none */
                    if (f % 2 == 0) {
                        EXPECT_STATUS(umirope_wrap_step_unchecked(&m, s, &mc, &ev), UMIROPE_STATUS_OK);
                    } else {
                        EXPECT_STATUS(umirope_wrap_step_cached(&m, s, &mc, &ev), UMIROPE_STATUS_OK);
                    }
                    events += ev.count;
                    EXPECT_STATUS(umirope_wrap_step_unchecked(&p, s, NULL, NULL), UMIROPE_STATUS_OK);
                    EXPECT(memcmp(&m, &q, sizeof m) == 0);
                    EXPECT(memcmp(&p, &q, sizeof p) == 0);
                }
            }
        }
        printf("     (%zu wrap events)\n", events);
        EXPECT(events > 100);
    }
    end();

    begin("unchecked wrap: what it refuses, wrap_step_cached refuses with the same status, and nothing changes "
          "(rope, cache, events)");
    {
        UmiropeRope r, zero;
        UmiropeWrapCache cache, before;
        static uint64_t words[UMIROPE_ROPE_WORDS + 1];
        static uint64_t cache_words[UMIROPE_WRAP_CACHE_WORDS + 1];
        UmiropeEvent buf[4];
        UmiropeEvents ev = {buf, 4, 0, 0};
        memset(&cache, 0, sizeof cache);
        swinging(&r, UMIROPE_VARIANT_MAGNITUDE_NR1, 0);
        for (int f = 0; f < 50; f++) (void)umirope_wrap_step_unchecked(&r, &field, &cache, NULL);
        memcpy(&before, &cache, sizeof before);
        EXPECT_STATUS(umirope_wrap_step_unchecked(NULL, &field, &cache, &ev), UMIROPE_STATUS_NULL_POINTER);
        UmiropeRope *odd_rope = (UmiropeRope *)(void *)((unsigned char *)words + 4);
        memcpy(odd_rope, &r, sizeof r);
        EXPECT_STATUS(umirope_wrap_step_unchecked(odd_rope, &field, &cache, &ev), UMIROPE_STATUS_MISALIGNED);
        memset(&zero, 0, sizeof zero);
        REFUSED_UNCHANGED(&zero, umirope_wrap_step_unchecked(&zero, &field, &cache, &ev),
                          UMIROPE_STATUS_NOT_INITIALIZED);
        REFUSED_UNCHANGED(&r, umirope_wrap_step_unchecked(&r, NULL, &cache, &ev), UMIROPE_STATUS_NULL_POINTER);
        UmiropeScenery damaged;
        memcpy(&damaged, &field, sizeof damaged);
        ((unsigned char *)&damaged)[40] ^= 1;
        REFUSED_UNCHANGED(&r, umirope_wrap_step_unchecked(&r, &damaged, &cache, &ev), UMIROPE_STATUS_CORRUPT);
        UmiropeWrapCache *odd = (UmiropeWrapCache *)(void *)((unsigned char *)cache_words + 4);
        REFUSED_UNCHANGED(&r, umirope_wrap_step_unchecked(&r, &field, odd, &ev), UMIROPE_STATUS_MISALIGNED);
        UmiropeEvents past = {buf, 4, 5, 0};
        REFUSED_UNCHANGED(&r, umirope_wrap_step_unchecked(&r, &field, &cache, &past), UMIROPE_STATUS_OUT_OF_RANGE);
        UmiropeEvents null_array = {NULL, 4, 0, 0};
        REFUSED_UNCHANGED(&r, umirope_wrap_step_unchecked(&r, &field, &cache, &null_array),
                          UMIROPE_STATUS_NULL_POINTER);
        /* mid-frame, with substeps: the checked call's refusals */
        UmiropeRope mid;
        memcpy(&mid, &r, sizeof mid);
        EXPECT_STATUS(umirope_wrap_advance(&mid), UMIROPE_STATUS_OK);
        REFUSED_UNCHANGED(&mid, umirope_wrap_step_unchecked(&mid, &field, &cache, &ev), UMIROPE_STATUS_OUT_OF_ORDER);
        UmiropeRope sub;
        memcpy(&sub, &r, sizeof sub);
        EXPECT_STATUS(umirope_set_substeps(&sub, 1), UMIROPE_STATUS_OK);
        REFUSED_UNCHANGED(&sub, umirope_wrap_step_unchecked(&sub, &field, &cache, &ev), UMIROPE_STATUS_UNSUPPORTED);
        EXPECT(memcmp(&before, &cache, sizeof cache) == 0);
        EXPECT(ev.count == 0 && ev.dropped == 0);
        /* and every single-byte change of a rope the library wrote: stepped,
         * or refused as the checked call refuses it, with nothing changed */
        int stepped = 0, refused = 0;
        for (size_t i = 0; i < sizeof r; i++) {
            for (int v = 0; v < 256; v += 85) {
                UmiropeRope x;
                memcpy(&x, &r, sizeof x);
                ((unsigned char *)&x)[i] = (unsigned char)(((unsigned char *)&x)[i] ^ (v | 1));
                if (unchecked_on(&x, &cache, &field)) {
                    stepped++;
                } else {
                    refused++;
                }
            }
        }
        printf("     (%d damaged ropes stepped, %d refused)\n", stepped, refused);
        EXPECT(stepped > 0 && refused > 0);
    }
    end();

    begin("unchecked wrap: any bytes in a rope's storage or its cache give a defined, bounded frame "
          "(random damage to ropes the library wrote, caches of any byte: the call returns, and a refusal is "
          "the checked call's and changes nothing)");
    {
        UmiropeRope r;
        UmiropeWrapCache cache;
        memset(&cache, 0, sizeof cache);
        swinging(&r, UMIROPE_VARIANT_RSQRT256_FOLDED, 1);
        int stepped = 0, frames = 0;
        for (int f = 0; f < 300; f++) {
            EXPECT_STATUS(umirope_wrap_step_unchecked(&r, &field, &cache, NULL), UMIROPE_STATUS_OK);
            if (f % 30 != 29) continue;
            frames++;
            for (int t = 0; t < 200; t++) {
                UmiropeRope x;
                UmiropeWrapCache c;
                memcpy(&x, &r, sizeof x);
                memcpy(&c, &cache, sizeof c);
                int flips = 1 + (int)(lcg() % 8);
                for (int k = 0; k < flips; k++) {
                    uint32_t bit = lcg() % (uint32_t)(sizeof x * 8);
                    ((unsigned char *)&x)[bit / 8] ^= (unsigned char)(1u << (bit % 8));
                    uint32_t cbit = lcg() % (uint32_t)(sizeof c * 8);
                    ((unsigned char *)&c)[cbit / 8] ^= (unsigned char)(1u << (cbit % 8));
                }
                stepped += unchecked_on(&x, &c, &field);
                /* a step of a damaged rope leaves a rope the next call takes */
                UmiropeRope y;
                memcpy(&y, &x, sizeof y);
                (void)umirope_wrap_step_unchecked(&y, &field, &c, NULL);
                (void)umirope_wrap_step_unchecked(&y, &field, &c, NULL);
            }
            for (int fill = 0; fill < 256; fill += 15) {
                UmiropeWrapCache junk;
                memset(&junk, fill, sizeof junk);
                stepped += unchecked_on(&r, &junk, &field);
            }
        }
        printf("     (%d damaged frames stepped)\n", stepped);
        EXPECT(frames == 10 && stepped > 0);
    }
    end();
}

/* ------------------------------------------------------------------------ */
/* The version, and the description to start from. */

static void version(void) {
    begin("version: umirope_version() is UMIROPE_VERSION, packed from its major, minor and patch");
    EXPECT(umirope_version() == UMIROPE_VERSION);
    EXPECT(UMIROPE_VERSION == ((UMIROPE_VERSION_MAJOR << 16) | (UMIROPE_VERSION_MINOR << 8) | UMIROPE_VERSION_PATCH));
    EXPECT(UMIROPE_VERSION_MINOR < 256 && UMIROPE_VERSION_PATCH < 256);
    end();
}

static void desc_default(void) {
    begin("desc: umirope_rope_desc_default() makes the rope it describes, and a field set on it is kept");
    UmiropeRopeDesc d = umirope_rope_desc_default();
    EXPECT(d.a.locked == 1 && d.a.pos.x == 0 && d.a.pos.y == 0);
    EXPECT(d.b.locked == 0 && d.b.pos.x == 0 && d.b.pos.y == PX(100));
    EXPECT(d.length == PX(100) && d.variant == UMIROPE_VARIANT_RSQRT256_FOLDED);
    UmiropeRope r;
    EXPECT_STATUS(umirope_rope_init(&r, &d), UMIROPE_STATUS_OK);
    UmiropeEnd b;
    UmiropeFx len = 0;
    EXPECT_STATUS(umirope_get_end(&r, UMIROPE_SIDE_B, &b), UMIROPE_STATUS_OK);
    EXPECT_STATUS(umirope_get_length(&r, &len), UMIROPE_STATUS_OK);
    EXPECT(b.pos.y == PX(100) && b.locked == 0 && len == PX(100));
    d.length = PX(60);
    EXPECT_STATUS(umirope_rope_init(&r, &d), UMIROPE_STATUS_OK);
    EXPECT_STATUS(umirope_get_length(&r, &len), UMIROPE_STATUS_OK);
    EXPECT(len == PX(60));
    end();
}

int main(void) {
    if (umirope_rope_size() != sizeof(UmiropeRope) || sizeof(UmiropeRope) != UMIROPE_ROPE_SIZE) {
        printf("FAIL setup: UmiropeRope's size\n");
        return 1;
    }
    make_level();
    path_limit();
    reel_limits();
    split_order();
    push_once();
    damaged_scenery();
    canonical_scenery();
    domain_edge();
    null_events();
    corner_order();
    refused_wrap();
    wrap_cache();
    wrap_unchecked();
    version();
    desc_default();
    printf("%d failed\n", failures);
    return failures == 0 ? 0 : 1;
}
