/* SPDX-License-Identifier: MIT */
/* A small C program built against an installed iwsim: loads a map, drives a chair, prints. */
#include <stdio.h>

#include <iwsim/iwsim.h>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  iws_error err;
  iws_map* map = NULL;
  if (iws_map_load_lab(argv[1], &map, &err) != IWS_OK) {
    fprintf(stderr, "%s\n", err.message);
    return 1;
  }
  iws_world_def def = iws_world_def_default();
  iws_world* world = NULL;
  if (iws_world_create(&def, map, &world, &err) != IWS_OK) return 1;
  iws_map_destroy(map);
  iws_robot_def chair = iws_robot_def_prototype(IWS_PRESET_SRF08);
  chair.x = 10.0;
  chair.y = 6.1;
  int id = 0;
  if (iws_world_add_robot(world, &chair, &id, &err) != IWS_OK) return 1;
  iws_world_set_motors(world, id, 0.1, 0.1);
  for (int i = 0; i < 50; ++i) iws_world_step(world);
  const iws_robot_state* s = iws_world_robot_state(world, id);
  printf("iwsim %s: x=%.3f hash=%016llx\n", iws_version(), s->x,
         (unsigned long long)iws_world_hash(world));
  const int moved = s->x > 10.5;
  iws_world_destroy(world); /* s pointed into the world: read before */
  return moved ? 0 : 1;
}
