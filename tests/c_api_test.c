/* SPDX-License-Identifier: MIT */
/* A C11 translation unit that includes every public header and drives the API from plain C. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "iwsim/base.h"
#include "iwsim/iwsim.h"
#include "iwsim/map.h"
#include "iwsim/robot.h"
#include "iwsim/sensor.h"
#include "iwsim/world.h"

static int failures = 0;
#define EXPECT(cond)                                                        \
  do {                                                                      \
    if (!(cond)) {                                                          \
      fprintf(stderr, "%s:%d: expected %s\n", __FILE__, __LINE__, #cond);   \
      ++failures;                                                           \
    }                                                                       \
  } while (0)

int main(void) {
  iws_error err;
  iws_map* map = iws_map_create("c", 20.0, 10.0, &err);
  EXPECT(map != NULL);
  EXPECT(iws_map_add_box(map, 1.0, 15.0, 0.5, 16.0, 9.5, &err) == IWS_OK);
  iws_world_def def = iws_world_def_default();
  def.noise = 0;
  iws_world* world = NULL;
  EXPECT(iws_world_create(&def, map, &world, &err) == IWS_OK);
  iws_map_destroy(map);
  iws_robot_def chair = iws_robot_def_prototype(IWS_PRESET_SRF08);
  chair.x = 5.0;
  chair.y = 5.0;
  int id = 0;
  EXPECT(iws_world_add_robot(world, &chair, &id, &err) == IWS_OK);
  EXPECT(id == 1);
  EXPECT(iws_world_set_motors(world, id, 0.15, 0.15) == IWS_OK);
  int steps = 0;
  while (!iws_world_robot_state(world, id)->collision && steps < 1000) {
    iws_world_step(world);
    ++steps;
  }
  const iws_robot_state* s = iws_world_robot_state(world, id);
  EXPECT(s->collision == 1);
  EXPECT(s->x + 0.81 * 1.04 < 15.0);
  EXPECT(s->proximity[0].status == IWS_PROX_OK);
  EXPECT(fabs(s->proximity[0].distance - (15.0 - s->x - 0.72)) < 1e-9);
  EXPECT(iws_world_hash(world) != 0);
  EXPECT(iws_world_set_motors(world, 99, 0, 0) == IWS_ERR_ARGUMENT);
  EXPECT(strcmp(iws_status_name(IWS_ERR_PARSE), "parse error") == 0);
  iws_world_destroy(world);
  printf("c_api: %d steps, %s\n", steps, failures ? "FAILED" : "ok");
  return failures ? 1 : 0;
}
