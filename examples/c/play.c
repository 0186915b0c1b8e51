/*
 * A C "engine" that plays the rope like the game, through umirope's C ABI:
 * throw the lure, hook on, pump the swing, let go, throw again and miss.
 *
 * The level is wrap.c's (a box, a triangle and a bent wall, the engine's
 * own arrays of raw 16.16 coordinates). Each rope is a player (end B)
 * standing at (125, 140) under the box with the lure (end A) in hand, on a
 * line of 1 px, gravity 0.25 px/frame^2:
 *
 *   rope 0  magnitude+lut256+1, no end collision
 *   rope 1  rsqrt256 folded, the player slides along surfaces
 *
 * and the same scripted session for both, decided each frame from what
 * the rope reports (umirope_get_play_state, umirope_get_end):
 *
 *   frame 0      let go of the line (the lure is stowed at the hand), and
 *                stand: the player's end locked
 *   frame 3      throw the lure straight up at 6 px/frame on 104 px of
 *                line, Arc solve: it hooks on the box (HOOKED)
 *   hooked       step off: the player's end free
 *   +1 to +80    pump with the swing (1/8 px/frame^2 along the tangent,
 *                the way the player moves); at +20, in place of that
 *                frame's pump, a push up and right (one push an end a
 *                frame)
 *   +81          let go: the player flies on, the line comes back to it
 *   +84          throw the lure back at 9 px/frame on 40 px of a spring
 *                line: it runs out of line and is pulled back (PULLED_BACK)
 *
 * The main loop prints, per frame and rope, one state line, one line per
 * verb result and one line per event:
 *
 *   s frame rope a.x a.y b.x b.y measured points a.locked thrown stowed limp
 *   p frame rope input push.x push.y              (umirope_pump's push)
 *   r frame rope side pos.x pos.y vel.x vel.y     (umirope_release's report)
 *   e frame rope kind side corner winding at.x at.y status
 *
 * The Rust test crates/umirope-ffi/tests/c_engine.rs compiles this file,
 * runs it and checks the trace is bit for bit the core's WrapRope verbs and
 * frames on the core's ArrayScenery over the same numbers.
 *
 * Build and run by hand:  make -C examples/c play   (FRAMES=60 for fewer)
 */
#include "example.h"

#define ROPES 2
#define EVENTS 16

static UmiropeScenery scenery;
static uint64_t scenery_memory[SCENERY_MEMORY_WORDS];

static UmiropeRope ropes[ROPES];
/* the frame each rope's throw hooked on, or -1 */
static int hooked_at[ROPES] = {-1, -1};

static const uint32_t variants[ROPES] = {UMIROPE_VARIANT_MAGNITUDE_NR1, UMIROPE_VARIANT_RSQRT256_FOLDED};
static const uint32_t collisions[ROPES] = {UMIROPE_END_COLLISION_OFF, UMIROPE_END_COLLISION_SLIDE};

static void build_scenery(void) {
    UmiropeSceneryDesc d = level();
    CHECK(umirope_scenery_init(&scenery, &d, scenery_memory, SCENERY_MEMORY_WORDS));
}

static void setup(UmiropeRope *rope, uint32_t variant, uint32_t collision) {
    UmiropeRopeDesc d;
    UmiropeVec2 g;
    memset(&d, 0, sizeof d);
    d.a.pos.x = PX(125);
    d.a.pos.y = PX(140);
    d.b = d.a;
    d.length = PX(1);
    d.variant = variant;
    CHECK(umirope_rope_init(rope, &d));
    g.x = 0;
    g.y = 16384; /* 0.25 px/frame^2 */
    CHECK(umirope_set_gravity(rope, g));
    CHECK(umirope_set_end_collision(rope, collision));
}

static void release(int f, int i) {
    UmiropeReleased r;
    CHECK(umirope_release(&ropes[i], UMIROPE_SIDE_B, &r));
    printf("r %d %d %u %" PRId32 " %" PRId32 " %" PRId32 " %" PRId32 "\n", f, i, (unsigned)r.side, r.pos.x, r.pos.y,
           r.vel.x, r.vel.y);
}

/* The session's verbs for rope i at frame f, before its frame. */
static void play(int f, int i) {
    UmiropeRope *rope = &ropes[i];
    UmiropePlayState ps;
    UmiropeEnd a, b;
    UmiropeSolve arc = {UMIROPE_SOLVE_KIND_ARC, 0, 0, 0};
    UmiropeSolve spring = {UMIROPE_SOLVE_KIND_SPRING, 0, 32768, 6554}; /* k 0.5, c 0.1 */
    CHECK(umirope_get_play_state(rope, &ps));
    CHECK(umirope_get_end(rope, UMIROPE_SIDE_A, &a));
    CHECK(umirope_get_end(rope, UMIROPE_SIDE_B, &b));
    if (f == 0) {
        release(f, i);
        CHECK(umirope_set_locked(rope, UMIROPE_SIDE_B, 1));
    } else if (f == 3) {
        CHECK(umirope_throw(rope, UMIROPE_SIDE_A, vec(0, PX(-6)), PX(104), arc));
    }
    if (hooked_at[i] < 0 && f > 3 && ps.thrown == UMIROPE_NO_SIDE && a.locked) {
        hooked_at[i] = f;
        CHECK(umirope_set_locked(rope, UMIROPE_SIDE_B, 0));
    }
    if (hooked_at[i] >= 0) {
        int t = f - hooked_at[i];
        if (t >= 1 && t <= 80 && t != 20) {
            /* pump with the swing: +1 while the player moves right */
            int input = b.vel.x >= 0 ? 1 : -1;
            UmiropeVec2 push;
            CHECK(umirope_pump(rope, UMIROPE_SIDE_B, input, 8192 /* 1/8 */, &push));
            printf("p %d %d %d %" PRId32 " %" PRId32 "\n", f, i, input, push.x, push.y);
        }
        if (t == 20) {
            CHECK(umirope_push(rope, UMIROPE_SIDE_B, vec(32768, -16384)));
        }
        if (t == 81) {
            release(f, i);
        }
        if (t == 84) {
            CHECK(umirope_throw(rope, UMIROPE_SIDE_A, vec(PX(-9), 0), PX(40), spring));
        }
    }
}

static void trace(int f, int i, const UmiropeEvents *ev) {
    UmiropeEnd a, b;
    UmiropeFx measured;
    UmiropePlayState ps;
    uint8_t limp;
    size_t points, k;
    CHECK(umirope_get_end(&ropes[i], UMIROPE_SIDE_A, &a));
    CHECK(umirope_get_end(&ropes[i], UMIROPE_SIDE_B, &b));
    CHECK(umirope_measured_length(&ropes[i], &measured));
    CHECK(umirope_point_count(&ropes[i], &points));
    CHECK(umirope_get_play_state(&ropes[i], &ps));
    CHECK(umirope_is_limp(&ropes[i], &limp));
    printf("s %d %d %" PRId32 " %" PRId32 " %" PRId32 " %" PRId32 " %" PRId32 " %zu %u %" PRIu32 " %" PRIu32 " %u\n",
           f, i, a.pos.x, a.pos.y, b.pos.x, b.pos.y, measured, points, (unsigned)a.locked, ps.thrown, ps.stowed,
           (unsigned)limp);
    for (k = 0; ev != NULL && k < ev->count; k++) {
        const UmiropeEvent *e = &ev->events[k];
        printf("e %d %d %u %u %u %d %" PRId32 " %" PRId32 " %d\n", f, i, (unsigned)e->kind, (unsigned)e->side,
               (unsigned)e->corner, (int)e->winding, e->at.x, e->at.y, (int)e->status);
    }
}

/* Refused verbs change no byte of the rope and write no output. */
static void show_refusals(void) {
    static UmiropeRope x, before;
    UmiropeVec2 push = {7, 7};
    UmiropeSolve none = {0, 0, 0, 0};
    UmiropeSolve arc = {UMIROPE_SOLVE_KIND_ARC, 0, 0, 0};
    UmiropeStatus s;
    setup(&x, UMIROPE_VARIANT_MAGNITUDE_NR1, UMIROPE_END_COLLISION_OFF);
    memcpy(&before, &x, sizeof x);
    s = umirope_pump(&x, UMIROPE_SIDE_B, 2, 8192, &push);
    fprintf(stderr, "pump input 2: %s, %s\n", umirope_status_name(s),
            memcmp(&x, &before, sizeof x) == 0 && push.x == 7 ? "nothing changed" : "CHANGED");
    s = umirope_throw(&x, UMIROPE_SIDE_A, vec(0, PX(-6)), PX(104), none);
    fprintf(stderr, "throw with no solve kind: %s, %s\n", umirope_status_name(s),
            memcmp(&x, &before, sizeof x) == 0 ? "nothing changed" : "CHANGED");
    CHECK(umirope_set_substeps(&x, 2));
    memcpy(&before, &x, sizeof x);
    s = umirope_throw(&x, UMIROPE_SIDE_A, vec(0, PX(-6)), PX(104), arc);
    fprintf(stderr, "throw with substeps: %s, %s\n", umirope_status_name(s),
            memcmp(&x, &before, sizeof x) == 0 ? "nothing changed" : "CHANGED");
}

int main(int argc, char **argv) {
    int frames = argc > 1 ? atoi(argv[1]) : 240;
    int f, i;
    static UmiropeEvent buf[EVENTS];
    UmiropeEvents ev;
    build_scenery();
    show_refusals();
    for (i = 0; i < ROPES; i++) {
        setup(&ropes[i], variants[i], collisions[i]);
    }
    printf("# s frame rope a.x a.y b.x b.y measured points a.locked thrown stowed limp\n");
    printf("# p frame rope input push.x push.y\n");
    printf("# r frame rope side pos.x pos.y vel.x vel.y\n");
    printf("# e frame rope kind side corner winding at.x at.y status\n");
    for (i = 0; i < ROPES; i++) {
        trace(0, i, NULL);
    }
    for (f = 0; f < frames; f++) {
        for (i = 0; i < ROPES; i++) {
            play(f, i);
            ev.events = buf;
            ev.capacity = EVENTS;
            ev.count = 0;
            ev.dropped = 0;
            CHECK(umirope_wrap_step(&ropes[i], &scenery, &ev));
            if (ev.dropped != 0) {
                fprintf(stderr, "frame %d rope %d: %zu events dropped\n", f, i, ev.dropped);
                return 1;
            }
            trace(f + 1, i, &ev);
        }
    }
    return 0;
}
