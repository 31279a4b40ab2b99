/* SPDX-License-Identifier: MIT */
/* The avoid firmware's local map: what its sonars have shown, in a square of cells that scrolls
 * with the chair (odometry frame, m). A sonar reads the nearest echo in its cone, so one reading
 * says two things: the whole sector nearer than the echo is empty, and something lies somewhere
 * on the arc at its range. Each reading clears the cells of its sector ("carving") and marks the
 * cells of its arc; a cell marked and not cleared since is an obstacle candidate. An arc that
 * only crossed open floor (a cone's edge reaching a side wall far ahead, the wings of an echo off
 * a face) is cleared when a later reading sees past it, but from one place a wide cone cannot
 * tell a narrow gap beside a box from the box: so a cell is *confirmed* only where two sonars'
 * arcs of the same cycle cross (avm_mark: the echo's point, found by the firmware), where a cone
 * met a known wall, or where a sideways sonar saw something near (trusted: its arc is narrow
 * there). The planner keeps to
 * confirmed cells from afar and treats the others as obstacles only near the chair, so it tries
 * a gap it cannot yet see and learns on the way in (avoid_plan.h).
 *
 * An arc is not marked where a reading has shown the floor empty in the last AVM_FRESH cycles:
 * the echo came from elsewhere on it (the nearest echo of a cone is somewhere on its arc, and
 * that part is known empty). The cost: something that moves in where the floor was seen empty
 * (a person, a door) is taken for an obstacle only once it is confirmed, or AVM_FRESH cycles on.
 *
 * Three more rules keep the wide cones' arcs from closing gaps the chair could pass:
 *  - each marked cell keeps where in it the echo lay (avm_point), so an obstacle is placed to a
 *    fraction of a millimetre, not to a cell: in a gap 0.2 m wider than the chair, 5 cm cells
 *    would take half the room;
 *  - where part of an arc already has AVM_EXPLAIN_HITS marks (the echo's source is on every arc,
 *    wherever the chair is), only that part is marked again and the rest is explained away;
 *  - an unconfirmed mark in a cone that goes unmarked for AVM_UNCONFIRMED_MISSES cycles is
 *    forgotten (an old arc's wing), one in no cone is kept (a corner in the blind gap between a
 *    front and a side cone as the chair turns past it).
 *
 * Memory: AVM_CELLS^2 cells of 14 bytes (about 360 KB at 160 x 160), static; no allocation. */
#ifndef IWFW_AVOID_MAP_H
#define IWFW_AVOID_MAP_H
#include <stdint.h>

#define AVM_CELLS 160   /* cells a side */
#define AVM_CELL 0.05   /* m a cell: the map covers 8 m x 8 m */
#define AVM_FRESH 40    /* cycles an empty cell stays known empty to ambiguous arcs */
#define AVM_EXPLAIN_HITS 6 /* marks an arc cell needs before the rest of its arc is explained away */
#define AVM_UNCONFIRMED_MISSES 12 /* cycles in view an unconfirmed mark lasts unless marked again */

typedef struct avm_cell {
  uint8_t hits;     /* arc marks since the cell was last cleared (saturating) */
  uint8_t sonars;   /* bits 0-6: crossings of two arcs found here (saturating); bit 7
                       (AVM_CONFIRMED_BIT): confirmed */
  uint16_t last;    /* the cycle of the last mark, modulo 2^16 */
  uint16_t cleared; /* the cycle it was last cleared, modulo 2^16 (0: never) */
  uint16_t crossed; /* the cycle of the last crossing counted here */
  int8_t ox, oy;    /* where in the cell the last mark put the echo, from its centre, in
                       AVM_OFFSET units: obstacles are placed closer than a cell's size */
  uint8_t misses;   /* cycles the cell was in a cone's view, short of its echo, and not marked
                       since its last mark (saturating) */
  uint16_t viewed;  /* the cycle of the last miss counted */
} avm_cell;

#define AVM_CONFIRMED_BIT 0x80u /* in avm_cell.sonars */
#define AVM_OFFSET (AVM_CELL / 250.0) /* m an offset unit: +-127 reaches past the cell's edge */

enum { AVM_FREE = 0, AVM_UNCONFIRMED = 1, AVM_CONFIRMED = 2 };

typedef struct avm_map {
  double x0, y0;    /* m: the odometry-frame corner of cell (0, 0) */
  uint16_t cycle;   /* the current cycle, modulo 2^16 */
  avm_cell cell[AVM_CELLS][AVM_CELLS]; /* [iy][ix] */
} avm_map;

/* An empty map centred on (x, y). */
void avm_reset(avm_map* m, double x, double y);
/* Keeps (x, y) within 2 m of the centre, moving the contents by whole cells. */
void avm_follow(avm_map* m, double x, double y);
/* How a reading's arc is marked. */
enum { AVM_CLEAR_ONLY = 0, AVM_MARK = 1, AVM_MARK_TRUSTED = 2 };
/* One reading: a sonar at (sx, sy) looking along `dir` with full aperture `cone` (rad) read
 * `range` m, or nothing within `far` m when range < 0. Clears the sector and, unless `how` is
 * AVM_CLEAR_ONLY (an echo explained by what is already known), marks the arc; a trusted sonar's
 * marks are confirmed at once. */
void avm_reading(avm_map* m, int how, double sx, double sy, double dir, double cone, double range,
                 double far);
/* Marks the cell holding (x, y) as a confirmed obstacle (where a cone met a known wall). */
void avm_mark(avm_map* m, double x, double y);
/* Two arcs of this cycle cross in the cell holding (x, y): the echoes may share that point, or
 * come from two things (one each). A point found again in `needed` cycles (the firmware calls
 * this only from places apart) is confirmed; a false one moves with the chair. */
void avm_crossing(avm_map* m, double x, double y, int needed);
/* AVM_FREE, AVM_UNCONFIRMED or AVM_CONFIRMED. Marks older than `max_age` cycles are forgotten
 * (odometry drifts; a box out of view is remembered for a while); an unconfirmed one also once it
 * has been in view AVM_UNCONFIRMED_MISSES cycles without being marked again (the wing of an old
 * arc), but not while no sonar sees it (a box's corner the chair has turned away from). */
static inline int avm_state(const avm_map* m, int ix, int iy, int max_age) {
  const avm_cell* c = &m->cell[iy][ix];
  if (!c->hits) return AVM_FREE;
  const uint16_t age = (uint16_t)(m->cycle - c->last);
  if (c->sonars & AVM_CONFIRMED_BIT) return age <= (uint16_t)max_age ? AVM_CONFIRMED : AVM_FREE;
  /* An unconfirmed mark lasts while readings keep making it: a real thing in view is marked again
   * every cycle, the wings of an old arc are not (they gather misses). Out of every cone, it is
   * kept (up to max_age). */
  return age <= (uint16_t)max_age && c->misses <= AVM_UNCONFIRMED_MISSES ? AVM_UNCONFIRMED : AVM_FREE;
}
/* Whether a confirmed cell (avm_state with max_age) lies in the cone of a reading (sonar at
 * (sx, sy), axis `dir`, aperture `cone`, range `range`) within `tol` m of its arc: the echo is
 * then what is already known, and its arc says nothing new. */
int avm_explains(const avm_map* m, double sx, double sy, double dir, double cone, double range,
                 double tol, int max_age);
/* Whether a reading has shown the floor at (x, y) empty in the last AVM_FRESH cycles. */
int avm_seen_empty(const avm_map* m, double x, double y);
/* Where the echo that marked cell (ix, iy) lies (odometry frame, m). */
void avm_point(const avm_map* m, int ix, int iy, double* x, double* y);
/* The cells (clamped to the map) of the square of half-side r (m) about (x, y). */
void avm_cells_near(const avm_map* m, double x, double y, double r, int* ix0, int* iy0, int* ix1,
                    int* iy1);
/* The cell holding (x, y), or 0 when it is outside the map. */
int avm_index(const avm_map* m, double x, double y, int* ix, int* iy);

#endif
