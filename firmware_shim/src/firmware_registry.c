/* SPDX-License-Identifier: MIT */
/* The firmware registry (iwhal/firmware.h): a fixed table, filled at load time, and the shared
 * objects loaded for names it does not hold. Compiled into each backend (one per program). */
#include "iwhal/firmware.h"

#include <dlfcn.h>
#include <stdio.h>
#include <string.h>

typedef struct entry {
  char name[IWH_MAX_FIRMWARE_NAME + 1];
  iwh_firmware_main main;
} entry;

static entry g_entries[IWH_MAX_FIRMWARE];
static int g_count;
static void* g_libs[IWH_MAX_FIRMWARE_LIBS];
static int g_lib_count;

int iwh_firmware_register(const char* name, iwh_firmware_main main) {
  if (!name || !*name || !main || strlen(name) > IWH_MAX_FIRMWARE_NAME) return -1;
  for (int i = 0; i < g_count; ++i)
    if (!strcmp(g_entries[i].name, name)) {
      g_entries[i].main = main;
      return 0;
    }
  if (g_count == IWH_MAX_FIRMWARE) return -1;
  strcpy(g_entries[g_count].name, name);
  g_entries[g_count].main = main;
  ++g_count;
  return 0;
}

/* A C identifier: what dlsym may be asked for (no versioned or odd names). */
static int is_identifier(const char* s) {
  if (!((*s >= 'a' && *s <= 'z') || (*s >= 'A' && *s <= 'Z') || *s == '_')) return 0;
  for (; *s; ++s)
    if (!((*s >= 'a' && *s <= 'z') || (*s >= 'A' && *s <= 'Z') || (*s >= '0' && *s <= '9') ||
          *s == '_'))
      return 0;
  return 1;
}

iwh_firmware_main iwh_firmware_find(const char* name) {
  if (!name || !*name || strlen(name) > IWH_MAX_FIRMWARE_NAME) return NULL;
  for (int i = 0; i < g_count; ++i)
    if (!strcmp(g_entries[i].name, name)) return g_entries[i].main;
  if (!is_identifier(name)) return NULL;
  for (int i = 0; i < g_lib_count; ++i) {
    void* sym = dlsym(g_libs[i], name);
    if (sym) {
      iwh_firmware_main fn;
      memcpy(&fn, &sym, sizeof fn); /* object to function pointer: POSIX guarantees it works */
      return fn;
    }
  }
  return NULL;
}

int iwh_firmware_count(void) { return g_count; }
const char* iwh_firmware_name(int i) { return i >= 0 && i < g_count ? g_entries[i].name : ""; }

int iwh_firmware_load_library(const char* path, char* msg, size_t cap) {
  if (!path || !*path) {
    if (msg && cap) snprintf(msg, cap, "no path");
    return -1;
  }
  if (g_lib_count == IWH_MAX_FIRMWARE_LIBS) {
    if (msg && cap) snprintf(msg, cap, "%s: more than %d firmware libraries", path, IWH_MAX_FIRMWARE_LIBS);
    return -1;
  }
  /* A bare name would be searched on the library path; a firmware library is a file. */
  char local[4096];
  if (!strchr(path, '/')) {
    if (snprintf(local, sizeof local, "./%s", path) >= (int)sizeof local) {
      if (msg && cap) snprintf(msg, cap, "%s: path too long", path);
      return -1;
    }
    path = local;
  }
  void* h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
  if (!h) {
    if (msg && cap) snprintf(msg, cap, "%s", dlerror());
    return -1;
  }
  g_libs[g_lib_count++] = h;
  return 0;
}
