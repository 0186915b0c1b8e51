/*
 * A tiny C "engine" that embeds umirope through its C ABI.
 *
 * It owns four ropes in static storage (no allocation anywhere), sets them
 * up with the numbers of assets/scenes/seed_grid.ron -- the source
 * material's 2x2 demo: Magnitude/Manhattan x both free/A locked, each rope
 * from end A over two pulleys to end B -- and runs a fixed 60 Hz main loop,
 * printing a trace of raw 16.16 integers: one line per rope per state,
 *
 *   frame rope a.x a.y b.x b.y length measured points
 *
 * State 0 is the scene as set up; state f is after f frames. The Rust test
 * crates/umirope-ffi/tests/c_engine.rs compiles this file with the system C
 * compiler, runs it and checks the trace is bit-for-bit the core's.
 *
 * Build and run by hand:  make -C examples/c run   (FRAMES=60 for fewer)
 */
#include "example.h"

#define ROPES 4

/* The engine's ropes: storage it owns, declared statically. */
static UmiropeRope ropes[ROPES];

/* What differs between the four cells of the seed grid. */
struct cell {
    const char *name;
    uint32_t variant;
    uint8_t a_locked;
};

static const struct cell cells[ROPES] = {
    {"Magnitude, both free", UMIROPE_VARIANT_MAGNITUDE_NR1, 0},
    {"Manhattan, both free", UMIROPE_VARIANT_MANHATTAN_NR1, 0},
    {"Magnitude, A locked", UMIROPE_VARIANT_MAGNITUDE_NR1, 1},
    {"Manhattan, A locked", UMIROPE_VARIANT_MANHATTAN_NR1, 1},
};

/* seed_grid.ron's numbers in 16.16: gravity (0, 0.3) px/frame^2 and
 * friction 0.99, rounded to nearest (0.3 * 65536 = 19660.8; 0.99 * 65536 =
 * 64880.64); everything else is a whole number of px. */
#define GRAVITY_Y 19661
#define FRICTION 64881

/* The rope of cell c; its two pulleys pushed on end B's side in order, or
 * (from_a) on end A's side in reverse order: the same rope either way. */
static void setup_pulleys(UmiropeRope *rope, const struct cell *c, int from_a) {
    UmiropeRopeDesc d;
    memset(&d, 0, sizeof d);
    d.a.pos = vec(UMIROPE_FX_INT(60), UMIROPE_FX_INT(130));
    d.a.locked = c->a_locked;
    d.b.pos = vec(UMIROPE_FX_INT(250), UMIROPE_FX_INT(110));
    d.length = UMIROPE_FX_INT(230);
    d.variant = c->variant;
    CHECK(umirope_rope_init(rope, &d));
    CHECK(umirope_set_gravity(rope, vec(0, GRAVITY_Y)));
    CHECK(umirope_set_friction(rope, FRICTION));
    CHECK(umirope_set_solve_rigid(rope));
    /* the two pulleys, A's side first */
    if (from_a) {
        CHECK(umirope_push_point(rope, UMIROPE_SIDE_A, vec(UMIROPE_FX_INT(200), UMIROPE_FX_INT(60))));
        CHECK(umirope_push_point(rope, UMIROPE_SIDE_A, vec(UMIROPE_FX_INT(120), UMIROPE_FX_INT(60))));
    } else {
        CHECK(umirope_push_point(rope, UMIROPE_SIDE_B, vec(UMIROPE_FX_INT(120), UMIROPE_FX_INT(60))));
        CHECK(umirope_push_point(rope, UMIROPE_SIDE_B, vec(UMIROPE_FX_INT(200), UMIROPE_FX_INT(60))));
    }
}

static void setup(UmiropeRope *rope, const struct cell *c) { setup_pulleys(rope, c, 0); }

/* Rope storage is canonical: one state is one set of bytes, however the
 * rope got there and whatever the storage held before, so peers can memcmp
 * or hash their ropes to detect a desync. And a damaged snapshot is
 * refused, not run. */
static void show_storage(void) {
    static UmiropeRope x, y, damaged;
    int f;
    memset(&x, 0x00, sizeof x);
    memset(&y, 0xA5, sizeof y);
    setup_pulleys(&x, &cells[1], 0);
    setup_pulleys(&y, &cells[1], 1);
    for (f = 0; f < 30; f++) {
        CHECK(umirope_step(&x));
        CHECK(umirope_step_all(&y, 1));
    }
    if (memcmp(&x, &y, sizeof x) != 0) {
        fprintf(stderr, "canonical storage: two ropes in one state differ in their bytes\n");
        exit(1);
    }
    fprintf(stderr, "canonical storage: same state, same bytes\n");
    memcpy(&damaged, &x, sizeof damaged);
    /* a bit of the substep count: the rope starts 8 bytes in, its effects'
     * tags 184 + 32 bytes into it (umirope::rope::raw) */
    ((unsigned char *)&damaged)[8 + 184 + 34] ^= 0x20;
    fprintf(stderr, "damaged snapshot: %s\n", umirope_status_name(umirope_step(&damaged)));
    if (umirope_step(&damaged) != UMIROPE_STATUS_CORRUPT) {
        exit(1);
    }
    /* bytes that come from outside (a snapshot restored, a save loaded) are
     * checked once where they come in, before the frame loop's unchecked
     * step takes them */
    if (umirope_rope_check(&damaged) != UMIROPE_STATUS_CORRUPT || umirope_rope_check(&x) != UMIROPE_STATUS_OK) {
        fprintf(stderr, "umirope_rope_check: a damaged snapshot passed, or a sound one did not\n");
        exit(1);
    }
}

/* A bad argument is refused and changes nothing: show it once, on stderr. */
static void show_refusals(void) {
    UmiropeRope copy;
    UmiropeStatus s;
    memcpy(&copy, &ropes[0], sizeof copy); /* a rope is plain data */
    s = umirope_push_point(&copy, UMIROPE_SIDE_A, vec(UMIROPE_FX_INT(20000), 0));
    fprintf(stderr, "push (20000, 0): %s\n", umirope_status_name(s));
    s = umirope_set_friction(&copy, UMIROPE_FX_INT(2));
    fprintf(stderr, "friction 2.0: %s\n", umirope_status_name(s));
    s = umirope_step(NULL);
    fprintf(stderr, "step(NULL): %s\n", umirope_status_name(s));
    if (memcmp(&copy, &ropes[0], sizeof copy) != 0) {
        fprintf(stderr, "a refused call changed the rope\n");
        exit(1);
    }
}

static void trace(int frame) {
    int i;
    for (i = 0; i < ROPES; i++) {
        UmiropeEnd a, b;
        UmiropeFx length, measured;
        size_t points;
        CHECK(umirope_get_end(&ropes[i], UMIROPE_SIDE_A, &a));
        CHECK(umirope_get_end(&ropes[i], UMIROPE_SIDE_B, &b));
        CHECK(umirope_get_length(&ropes[i], &length));
        CHECK(umirope_measured_length(&ropes[i], &measured));
        CHECK(umirope_point_count(&ropes[i], &points));
        printf("%d %d %" PRId32 " %" PRId32 " %" PRId32 " %" PRId32 " %" PRId32 " %" PRId32 " %zu\n", frame, i,
               a.pos.x, a.pos.y, b.pos.x, b.pos.y, length, measured, points);
    }
}

int main(int argc, char **argv) {
    int frames = argc > 1 ? atoi(argv[1]) : 600;
    int f, i;
    if (umirope_rope_size() != sizeof(UmiropeRope) || umirope_rope_align() > _Alignof(UmiropeRope)) {
        fprintf(stderr, "header and library disagree on the rope's size\n");
        return 1;
    }
    for (i = 0; i < ROPES; i++) {
        setup(&ropes[i], &cells[i]);
        fprintf(stderr, "rope %d: %s\n", i, cells[i].name);
    }
    show_refusals();
    show_storage();
    printf("# frame rope a.x a.y b.x b.y length measured points\n");
    trace(0);
    /* the main loop: one fixed 60 Hz step per frame. Only the library's
     * calls write these ropes, so the frame loop's step, which checks only
     * what keeps a step defined (umirope_step_all checks each rope whole) */
    for (f = 1; f <= frames; f++) {
        CHECK(umirope_step_all_unchecked(ropes, ROPES));
        trace(f);
    }
    return 0;
}
