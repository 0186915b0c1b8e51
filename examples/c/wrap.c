/*
 * A C "engine" whose ropes wrap round its level, through umirope's C ABI.
 *
 * The level is the engine's own arrays of raw 16.16 coordinates: a box, a
 * triangle and a bent wall under and beside a hook at (100, 0). The
 * scenery is built over them once, in memory the engine owns (sized by
 * umirope_scenery_sizes, declared statically); nothing is allocated.
 * Three ropes hang from the hook with a lure thrown from three places:
 *
 *   rope 0  magnitude+lut256+1, rigid, no end collision, umirope_wrap_step
 *   rope 1  rsqrt256 folded, Arc, the lure slides along surfaces,
 *           umirope_wrap_advance / umirope_wrap_sweep / umirope_wrap_constrain
 *   rope 2  manhattan+lut256+1, Arc, the lure thrown up and back sticks
 *           where it hits
 *
 * and the main loop prints, per frame and rope, one state line and one
 * line per wrap event:
 *
 *   s frame rope a.x a.y b.x b.y measured points b.locked
 *   e frame rope kind side corner winding at.x at.y status
 *
 * The Rust test crates/umirope-ffi/tests/c_engine.rs compiles this file,
 * runs it and checks the trace is bit for bit the core's WrapRope on the
 * core's ArrayScenery over the same numbers.
 *
 * Build and run by hand:  make -C examples/c wrap   (FRAMES=60 for fewer)
 */
#include "example.h"

#define ROPES 3
#define EVENTS 16

/* The scenery and the memory it derives (SCENERY_MEMORY_WORDS: example.h). */
static UmiropeScenery scenery;
static uint64_t scenery_memory[SCENERY_MEMORY_WORDS];

static UmiropeRope ropes[ROPES];

struct cell {
    uint32_t variant;
    int arc;
    uint32_t collision;
    int split;
    int32_t lure_x, lure_y; /* px */
    int32_t vel_x, vel_y;   /* px/frame: how it is thrown */
};

static const struct cell cells[ROPES] = {
    {UMIROPE_VARIANT_MAGNITUDE_NR1, 0, UMIROPE_END_COLLISION_OFF, 0, 20, 100, 2, 0},
    {UMIROPE_VARIANT_RSQRT256_FOLDED, 1, UMIROPE_END_COLLISION_SLIDE, 1, 190, 60, 2, 0},
    {UMIROPE_VARIANT_MANHATTAN_NR1, 1, UMIROPE_END_COLLISION_STICK, 0, 60, 40, -3, -2},
};

static void setup(UmiropeRope *rope, const struct cell *c) {
    UmiropeRopeDesc d;
    UmiropeVec2 g;
    memset(&d, 0, sizeof d);
    d.a.pos.x = PX(100);
    d.a.pos.y = PX(0);
    d.a.locked = 1;
    d.b.pos.x = PX(c->lure_x);
    d.b.pos.y = PX(c->lure_y);
    d.b.vel.x = PX(c->vel_x);
    d.b.vel.y = PX(c->vel_y);
    d.length = PX(128);
    d.variant = c->variant;
    CHECK(umirope_rope_init(rope, &d));
    g.x = 0;
    g.y = 16384; /* 0.25 px/frame^2 */
    CHECK(umirope_set_gravity(rope, g));
    CHECK(c->arc ? umirope_set_solve_arc(rope) : umirope_set_solve_rigid(rope));
    CHECK(umirope_set_end_collision(rope, c->collision));
}

/* A level with a bad shape is refused, naming it; the good one is sized. */
static void build_scenery(void) {
    static const UmiropeBox bad[] = {{{PX(0), PX(0)}, {PX(10), PX(10)}}, {{PX(5), PX(5)}, {PX(5), PX(9)}}};
    UmiropeSceneryDesc d = level();
    UmiropeScenerySizes sizes;
    UmiropeSceneryReport report;
    d.boxes = bad;
    d.box_count = 2;
    CHECK(umirope_scenery_check(&d, SCENERY_MEMORY_WORDS, &report));
    fprintf(stderr, "bad level: %s, list %u index %zu problem %u\n", umirope_status_name(report.status),
            (unsigned)report.list, report.index, (unsigned)report.problem);
    if (umirope_scenery_init(&scenery, &d, scenery_memory, SCENERY_MEMORY_WORDS) != UMIROPE_STATUS_INVALID_SHAPE) {
        exit(1);
    }
    d = level();
    CHECK(umirope_scenery_sizes(&d, &sizes));
    fprintf(stderr, "scenery: %zu words of memory, %zu corners, %zu cell starts, %zu entries\n", sizes.words,
            sizes.corners, sizes.cells, sizes.entries);
    if (sizes.words > SCENERY_MEMORY_WORDS) {
        fprintf(stderr, "SCENERY_MEMORY_WORDS is too small\n");
        exit(1);
    }
    CHECK(umirope_scenery_init(&scenery, &d, scenery_memory, SCENERY_MEMORY_WORDS));
}

static void frame(int i, UmiropeEvents *ev) {
    if (cells[i].split) {
        /* the engine's own code may run between these */
        CHECK(umirope_wrap_advance(&ropes[i]));
        CHECK(umirope_wrap_sweep(&ropes[i], &scenery, ev));
        CHECK(umirope_wrap_constrain(&ropes[i], &scenery, ev));
    } else {
        CHECK(umirope_wrap_step(&ropes[i], &scenery, ev));
    }
}

static void trace(int f, int i, const UmiropeEvents *ev) {
    UmiropeEnd a, b;
    UmiropeFx measured;
    size_t points, k;
    CHECK(umirope_get_end(&ropes[i], UMIROPE_SIDE_A, &a));
    CHECK(umirope_get_end(&ropes[i], UMIROPE_SIDE_B, &b));
    CHECK(umirope_measured_length(&ropes[i], &measured));
    CHECK(umirope_point_count(&ropes[i], &points));
    printf("s %d %d %" PRId32 " %" PRId32 " %" PRId32 " %" PRId32 " %" PRId32 " %zu %u\n", f, i, a.pos.x, a.pos.y,
           b.pos.x, b.pos.y, measured, points, (unsigned)b.locked);
    for (k = 0; ev != NULL && k < ev->count; k++) {
        const UmiropeEvent *e = &ev->events[k];
        printf("e %d %d %u %u %u %d %" PRId32 " %" PRId32 " %d\n", f, i, (unsigned)e->kind, (unsigned)e->side,
               (unsigned)e->corner, (int)e->winding, e->at.x, e->at.y, (int)e->status);
    }
}

/* A rope copied between umirope_wrap_sweep and its constrain is a snapshot of
 * the frame midway: the copy runs on exactly as the original. */
static void show_snapshot(void) {
    static UmiropeRope x, y;
    int f;
    setup(&x, &cells[1]);
    for (f = 0; f < 40; f++) {
        CHECK(umirope_wrap_step(&x, &scenery, NULL));
    }
    CHECK(umirope_wrap_advance(&x));
    CHECK(umirope_wrap_sweep(&x, &scenery, NULL));
    memcpy(&y, &x, sizeof y);
    for (f = 0; f < 100; f++) {
        CHECK(umirope_wrap_constrain(&x, &scenery, NULL));
        CHECK(umirope_wrap_constrain(&y, &scenery, NULL));
        CHECK(umirope_wrap_advance(&x));
        CHECK(umirope_wrap_advance(&y));
        CHECK(umirope_wrap_sweep(&x, &scenery, NULL));
        CHECK(umirope_wrap_sweep(&y, &scenery, NULL));
    }
    fprintf(stderr, "mid-frame snapshot: %s\n", memcmp(&x, &y, sizeof x) == 0 ? "same bytes" : "DIFFERS");
}

int main(int argc, char **argv) {
    int frames = argc > 1 ? atoi(argv[1]) : 600;
    int f, i;
    static UmiropeEvent buf[EVENTS];
    UmiropeEvents ev;
    build_scenery();
    show_snapshot();
    for (i = 0; i < ROPES; i++) {
        setup(&ropes[i], &cells[i]);
    }
    printf("# s frame rope a.x a.y b.x b.y measured points b.locked\n");
    printf("# e frame rope kind side corner winding at.x at.y status\n");
    for (i = 0; i < ROPES; i++) {
        trace(0, i, NULL);
    }
    for (f = 1; f <= frames; f++) {
        for (i = 0; i < ROPES; i++) {
            ev.events = buf;
            ev.capacity = EVENTS;
            ev.count = 0;
            ev.dropped = 0;
            frame(i, &ev);
            if (ev.dropped != 0) {
                fprintf(stderr, "frame %d rope %d: %zu events dropped\n", f, i, ev.dropped);
                return 1;
            }
            trace(f, i, &ev);
        }
    }
    return 0;
}
