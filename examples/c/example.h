/*
 * What the C examples share: the includes, PX and CHECK, vec(), and the
 * level of the wrapping ones (wrap.c, play.c) as the engine's own arrays.
 * Each of these is static (or a macro): an example includes this header
 * once, in its one source file.
 */
#ifndef UMIROPE_EXAMPLE_H
#define UMIROPE_EXAMPLE_H

#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "umirope.h"

_Static_assert(sizeof(UmiropeRope) == UMIROPE_ROPE_SIZE, "UmiropeRope must be UMIROPE_ROPE_SIZE bytes");

/* A whole number of px in 16.16. */
#define PX(n) UMIROPE_FX_INT(n)

/* Any status but OK is a bug in the engine: say which call and stop. */
#define CHECK(call)                                                                  \
    do {                                                                             \
        UmiropeStatus status_ = (call);                                              \
        if (status_ != UMIROPE_STATUS_OK) {                                          \
            fprintf(stderr, "%s:%d: %s: %s\n", __FILE__, __LINE__, #call,            \
                    umirope_status_name(status_));                                   \
            exit(1);                                                                 \
        }                                                                            \
    } while (0)

static inline UmiropeVec2 vec(int32_t x, int32_t y) {
    UmiropeVec2 v;
    v.x = x;
    v.y = y;
    return v;
}

/* The scenery's memory, in words: the engines ask umirope_scenery_sizes()
 * at start-up how much the level needs (a level editor would write it out). */
#define SCENERY_MEMORY_WORDS 256

/* The level of the wrapping examples, as the engine keeps it: a box, a
 * triangle and a bent wall, in raw 16.16 px, on 32 px grid cells. */
static inline UmiropeSceneryDesc level(void) {
    static const UmiropeBox boxes[] = {{{PX(110), PX(60)}, {PX(140), PX(80)}}};
    static const UmiropeVec2 triangle[] = {{PX(40), PX(120)}, {PX(70), PX(150)}, {PX(20), PX(150)}};
    static const UmiropeVec2 wall[] = {{PX(160), PX(100)}, {PX(190), PX(120)}, {PX(195), PX(170)}};
    static const UmiropePolygon polygons[] = {{triangle, 3}};
    static const UmiropePolyline polylines[] = {{wall, 3, 0}};
    UmiropeSceneryDesc d;
    memset(&d, 0, sizeof d);
    d.boxes = boxes;
    d.box_count = 1;
    d.polygons = polygons;
    d.polygon_count = 1;
    d.polylines = polylines;
    d.polyline_count = 1;
    d.cell_log2 = 5; /* 32 px cells */
    return d;
}

#endif /* UMIROPE_EXAMPLE_H */
