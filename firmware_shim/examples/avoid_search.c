/* SPDX-License-Identifier: MIT */
#include "avoid_search.h"

#include <math.h>
#include <string.h>

#include "examples.h"

#define HEADINGS 48
#define CELL 0.05
#define SPAN 160 /* lattice cells a side around the start */
#define SLOTS (2 * AVS_MAX_NODES)

typedef struct node {
  float x, y, dir, g;
  int32_t parent;
  int8_t move; /* index into kMoves, -1 for the start */
} node;

typedef struct move {
  int direction;     /* +1, -1, 0 (turn in place) */
  double curvature;  /* 1/m */
  double amount;     /* m along (arcs) or rad (turns) */
  double cost;
} move;

static const move kMoves[] = {
    {+1, -1.5, 0.15, 0.15}, {+1, -0.75, 0.15, 0.15}, {+1, 0, 0.15, 0.15},
    {+1, 0.75, 0.15, 0.15}, {+1, 1.5, 0.15, 0.15},   {-1, -1.5, 0.15, 0.375},
    {-1, 0, 0.15, 0.375},   {-1, 1.5, 0.15, 0.375},  {0, 0, 2 * 2 * IWFW_PI / HEADINGS, 0.12},
    {0, 0, -2 * 2 * IWFW_PI / HEADINGS, 0.12}};
#define MOVES ((int)(sizeof kMoves / sizeof kMoves[0]))
#define SWITCH_COST 0.3 /* m: changing between forwards, backwards and turning */

static node g_nodes[AVS_MAX_NODES];
static int32_t g_keys[SLOTS]; /* lattice key + 1, 0 empty */
static float g_best[SLOTS];
static struct {
  float f;
  int32_t node;
} g_heap[AVS_MAX_NODES];
static int g_heap_n;

static void heap_push(float f, int32_t n) {
  int i = g_heap_n++;
  while (i > 0 && g_heap[(i - 1) / 2].f > f) g_heap[i] = g_heap[(i - 1) / 2], i = (i - 1) / 2;
  g_heap[i].f = f, g_heap[i].node = n;
}

static int32_t heap_pop(void) {
  const int32_t top = g_heap[0].node;
  const float f = g_heap[--g_heap_n].f;
  const int32_t last = g_heap[g_heap_n].node;
  int i = 0;
  for (;;) {
    int c = 2 * i + 1;
    if (c >= g_heap_n) break;
    if (c + 1 < g_heap_n && g_heap[c + 1].f < g_heap[c].f) ++c;
    if (g_heap[c].f >= f) break;
    g_heap[i] = g_heap[c], i = c;
  }
  g_heap[i].f = f, g_heap[i].node = last;
  return top;
}

/* The slot of a lattice key (found, or the empty one it would go in); -1 when the set is full. */
static int slot_of(int32_t key) {
  uint32_t h = (uint32_t)key * 2654435761u;
  for (int probe = 0; probe < SLOTS; ++probe) {
    const int s = (int)((h + (uint32_t)probe) % SLOTS);
    if (g_keys[s] == 0 || g_keys[s] == key + 1) return s;
  }
  return -1;
}

static int32_t key_of(avp_pose o, double x, double y, double dir) {
  const int ix = (int)floor((x - o.x) / CELL) + SPAN / 2, iy = (int)floor((y - o.y) / CELL) + SPAN / 2;
  if (ix < 0 || iy < 0 || ix >= SPAN || iy >= SPAN) return -1;
  int ih = (int)lround(dir / (2 * IWFW_PI / HEADINGS)) % HEADINGS;
  if (ih < 0) ih += HEADINGS;
  return (ih * SPAN + iy) * SPAN + ix;
}

static avp_pose end_of(avp_pose p, const move* m, double t) {
  if (m->direction == 0) {
    avp_pose q = p;
    q.dir = iwfw_wrap(p.dir + m->amount * t);
    return q;
  }
  return avp_along(p, m->curvature, m->direction * m->amount * t);
}

int avs_search(const avp_body* b, const avp_points* pts, const avn_field* nav, avp_pose start,
               avp_goal goal, const avs_settings* s, avs_plan* out) {
  out->n = 0, out->reaches_goal = 0, out->expanded = 0;
  memset(g_keys, 0, sizeof g_keys);
  g_heap_n = 0;
  const double target = fmax(0.0, avp_to_go(nav, s->guide, goal, start) - s->progress);
  /* Already nearer something than the margin (a point marked late, odometry drift): moves may
   * keep that little room, never less, so that the chair can get out. */
  const double room0 = avp_clearance(b, pts, start, s->margin);
  const double margin = room0 < s->margin ? fmax(0.0, room0 - 0.005) : s->margin;
  int nn = 0;
  g_nodes[nn++] = (node){(float)start.x, (float)start.y, (float)start.dir, 0.0f, -1, -1};
  const int32_t k0 = key_of(start, start.x, start.y, start.dir);
  const int s0 = slot_of(k0);
  g_keys[s0] = k0 + 1, g_best[s0] = 0;
  heap_push((float)(1.5 * fmax(0.0, avp_to_go(nav, s->guide, goal, start) - target)), 0);
  int found = -1;
  while (g_heap_n > 0) {
    const int32_t at = heap_pop();
    const node cur = g_nodes[at];
    const avp_pose p = {cur.x, cur.y, cur.dir};
    const int32_t key = key_of(start, p.x, p.y, p.dir);
    const int sl = key >= 0 ? slot_of(key) : -1;
    if (sl >= 0 && g_keys[sl] && g_best[sl] < cur.g) continue; /* reached more cheaply since */
    if (at != 0) {
      if (hypot(p.x - goal.x, p.y - goal.y) < 0.75 * s->reach) {
        found = at, out->reaches_goal = 1;
        break;
      }
      if (avp_to_go(nav, s->guide, goal, p) <= target) {
        found = at;
        break;
      }
    }
    if (++out->expanded > s->max_expansions) break;
    for (int mi = 0; mi < MOVES; ++mi) {
      const move* m = &kMoves[mi];
      int ok = 1;
      avp_pose q = p;
      for (int k = 1; k <= 3 && ok; ++k) {
        q = end_of(p, m, k / 3.0);
        ok = avp_free(b, pts, q, margin);
      }
      if (!ok) continue;
      double g = cur.g + m->cost;
      if (cur.move >= 0 && kMoves[cur.move].direction != m->direction) g += SWITCH_COST;
      const int32_t qk = key_of(start, q.x, q.y, q.dir);
      if (qk < 0) continue; /* off the lattice */
      const int qs = slot_of(qk);
      if (qs < 0 || nn >= AVS_MAX_NODES || g_heap_n >= AVS_MAX_NODES) goto done;
      if (g_keys[qs] && g_best[qs] <= g) continue;
      g_keys[qs] = qk + 1, g_best[qs] = (float)g;
      g_nodes[nn] = (node){(float)q.x, (float)q.y, (float)q.dir, (float)g, at, (int8_t)mi};
      const double h = fmax(0.0, avp_to_go(nav, s->guide, goal, q) - target);
      heap_push((float)(g + 1.5 * h), nn);
      ++nn;
    }
  }
done:
  if (found < 0) return 0;
  /* The steps from the start: walk back, then reverse (keeping the first AVS_MAX_PATH). */
  static int32_t chain[AVS_MAX_NODES];
  int len = 0;
  for (int32_t i = found; i > 0 && len < AVS_MAX_NODES; i = g_nodes[i].parent) chain[len++] = i;
  for (int k = 0; k < len && out->n < AVS_MAX_PATH; ++k) {
    const node* nd = &g_nodes[chain[len - 1 - k]];
    const move* m = &kMoves[nd->move];
    avs_step* st = &out->step[out->n++];
    st->direction = m->direction;
    st->curvature = m->curvature;
    st->length = m->direction ? m->amount : 0;
    st->turn = m->direction ? 0 : m->amount;
    st->to.x = nd->x, st->to.y = nd->y, st->to.dir = nd->dir;
  }
  if (len > AVS_MAX_PATH) out->reaches_goal = 0;
  return 1;
}
