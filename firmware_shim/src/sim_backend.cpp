// SPDX-License-Identifier: MIT
// The simulated HAL backend: firmware linked in the same process as an iwsim world, in lockstep.
//
// Each firmware instance runs as a coroutine (ucontext) on its own stack. iwh_wait_cycle() swaps
// back to the scheduler, which runs the next instance; once all have yielded, their motor
// commands go to the world and it steps once. One thread, no clock: fully deterministic.
#include <ucontext.h>

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "iwhal/hal.h"
#include "iwhal/sim_control.h"
#include "iwproto/world_report.h"

static_assert((int)IWH_FAULT_STUCK == (int)IWP_FAULT_STUCK && (int)IWH_FAULT_NOISE == (int)IWP_FAULT_NOISE &&
                  (int)IWH_FAULT_WEAK_MOTOR == (int)IWP_FAULT_WEAK_MOTOR,
              "the HAL's fault kinds are the boards'");

namespace {

constexpr size_t kStackBytes = 256 * 1024;

struct Instance {
  iwh_sim* sim = nullptr;
  int robot_id = 0;
  iwh_firmware_main main = nullptr;
  std::map<std::string, float> params;
  std::unique_ptr<char[]> stack;
  ucontext_t ctx;
  bool started = false, done = false;
  float motors[2] = {0, 0};
  float joystick[2] = {0, 0};
  iwp_board_faults faults;   // the boards' faults (iwproto/world_report.h), as iwbridge's
  int64_t ticks[2] = {0, 0};  // what the firmware reads this cycle
  int channels = 0;
  iwh_prox_kind kinds[IWS_MAX_SENSORS];
  iwh_proximity readings[IWS_MAX_SENSORS];  // this cycle's, faults applied
};

}  // namespace

struct iwh_sim {
  iws_world* world = nullptr;
  std::vector<std::unique_ptr<Instance>> instances;  // ascending robot id
  ucontext_t scheduler;
  Instance* current = nullptr;
  uint64_t cycles = 0;
  uint32_t cycle_us = 100000;
  iwh_log_sink sink = nullptr;
  void* sink_user = nullptr;
};

namespace {

thread_local Instance* g_current = nullptr;  // the instance whose firmware is running

float clamp1(float v) { return v != v ? 0.0f : (v > 1 ? 1 : (v < -1 ? -1 : v)); }

// The HAL's resolution, the same in every backend (the boards' protocol carries these):
// motor powers and joystick axes in steps of 1/10000, readings as 16-bit unsigned integers.
float quantise_unit(float v) { return (float)std::lround(clamp1(v) * 10000.0f) / 10000.0f; }

Instance* find(const iwh_sim* sim, int robot_id) {
  if (!sim) return nullptr;
  for (const auto& in : sim->instances)
    if (in->robot_id == robot_id) return in.get();
  return nullptr;
}


bool parse_params(const char* text, std::map<std::string, float>* out) {
  if (!text) return true;
  std::string s(text);
  size_t at = 0;
  while (at < s.size()) {
    size_t end = s.find(',', at);
    if (end == std::string::npos) end = s.size();
    std::string item = s.substr(at, end - at);
    size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0) return false;
    char* stop = nullptr;
    const std::string value = item.substr(eq + 1);
    double v = std::strtod(value.c_str(), &stop);
    if (value.empty() || *stop != '\0' || !std::isfinite(v)) return false;
    (*out)[item.substr(0, eq)] = (float)v;
    at = end + 1;
  }
  return true;
}

// The chair's view of the world's readings (the boards' conversion), with the injected faults.
void read_channels(Instance& in) {
  iwp_channel ch[IWS_MAX_SENSORS];
  in.channels = iwp_world_channels(in.sim->world, in.robot_id, ch, IWS_MAX_SENSORS);
  iwp_board_faults_channels(&in.faults, ch, in.channels);
  for (int k = 0; k < in.channels; ++k) {
    in.kinds[k] = ch[k].kind == 0 ? IWH_PROX_SONAR_MM : IWH_PROX_IR_RAW;
    in.readings[k] = iwh_proximity{ch[k].status == IWP_PROX_OK ? IWH_PROX_OK : IWH_PROX_NO_ECHO,
                                   ch[k].status == IWP_PROX_OK ? (int32_t)ch[k].value : 0};
  }
  const iws_robot_state* s = iws_world_robot_state(in.sim->world, in.robot_id);
  const int64_t now[2] = {s->encoder_ticks[0], s->encoder_ticks[1]};
  iwp_board_faults_encoders(&in.faults, now, in.ticks);
}

void trampoline() {
  Instance* in = g_current;
  in->main();
  in->done = true;  // returning ends the instance; uc_link resumes the scheduler
  in->motors[0] = in->motors[1] = 0;
}

// getcontext returns twice (like setjmp), so it lives apart from the scheduler's loop, whose
// locals it could otherwise clobber.
__attribute__((noinline)) void prepare_context(Instance& in) {
  in.started = true;
  getcontext(&in.ctx);
  in.ctx.uc_stack.ss_sp = in.stack.get();
  in.ctx.uc_stack.ss_size = kStackBytes;
  in.ctx.uc_link = &in.sim->scheduler;
  makecontext(&in.ctx, trampoline, 0);
}

// The world's power from a HAL command exactly as iwbridge computes it from the wire's integer
// (iwp_board_motor_power), so a firmware drives the same trajectory either way.
void apply_motors(iwh_sim* sim) {
  for (const auto& in : sim->instances)
    iws_world_set_motors(sim->world, in->robot_id, iwp_board_motor_power(&in->faults, 0, in->motors[0]),
                         iwp_board_motor_power(&in->faults, 1, in->motors[1]));
}

void default_sink(void*, int robot_id, uint64_t t_us, const char* line) {
  std::fprintf(stderr, "t=%.3f robot %d: %s\n", (double)t_us * 1e-6, robot_id, line);
}


}  // namespace

extern "C" {

iwh_sim* iwh_sim_create(iws_world* world, iws_error* err) {
  if (!world) {
    iws_error_set(err, IWS_ERR_ARGUMENT, "iwh_sim_create: NULL world");
    return nullptr;
  }
  iwh_sim* sim = new iwh_sim();
  sim->world = world;
  sim->cycle_us = (uint32_t)std::llround(iws_world_get_def(world)->dt * 1e6);
  sim->sink = default_sink;
  return sim;
}

void iwh_sim_destroy(iwh_sim* sim) {
  if (!sim) return;
  iws_world_destroy(sim->world);
  delete sim;
}

iws_status iwh_sim_attach(iwh_sim* sim, int robot_id, iwh_firmware_main fw, const char* params,
                          iws_error* err) {
  if (!sim || !fw) return iws_error_set(err, IWS_ERR_ARGUMENT, "iwh_sim_attach: NULL argument");
  if (!iws_world_robot_state(sim->world, robot_id))
    return iws_error_set(err, IWS_ERR_ARGUMENT, "robot %d is not in the world", robot_id);
  if (find(sim, robot_id)) return iws_error_set(err, IWS_ERR_VALUE, "robot %d already has firmware", robot_id);
  auto in = std::make_unique<Instance>();
  if (!parse_params(params, &in->params))
    return iws_error_set(err, IWS_ERR_VALUE, "firmware parameters \"%s\": expected name=number,...",
                params);
  in->sim = sim;
  in->robot_id = robot_id;
  in->main = fw;
  in->stack.reset(new char[kStackBytes]);
  const iws_robot_state* s = iws_world_robot_state(sim->world, robot_id);
  const int64_t ticks[2] = {s->encoder_ticks[0], s->encoder_ticks[1]};
  iwp_board_faults_init(&in->faults, iws_world_get_def(sim->world)->seed, robot_id, ticks);
  in->ticks[0] = ticks[0], in->ticks[1] = ticks[1];
  size_t at = 0;
  while (at < sim->instances.size() && sim->instances[at]->robot_id < robot_id) ++at;
  sim->instances.insert(sim->instances.begin() + (long)at, std::move(in));
  return IWS_OK;
}

int iwh_sim_run(iwh_sim* sim, int cycles) {
  if (!sim) return 0;
  int run = 0;
  for (; run < cycles; ++run) {
    bool any = false;
    for (const auto& p : sim->instances) {
      Instance& in = *p;
      if (!in.done && !iws_world_robot_state(sim->world, in.robot_id)) in.done = true;  // removed
      if (in.done) continue;
      any = true;
      read_channels(in);
      g_current = &in;
      sim->current = &in;
      if (!in.started) prepare_context(in);
      swapcontext(&sim->scheduler, &in.ctx);
      g_current = nullptr;
      sim->current = nullptr;
    }
    if (!any && !sim->instances.empty()) break;  // every firmware has ended
    apply_motors(sim);
    iws_world_step(sim->world);
    ++sim->cycles;
  }
  return run;
}

iws_status iwh_sim_set_joystick(iwh_sim* sim, int robot_id, float x, float y) {
  Instance* in = find(sim, robot_id);
  if (!in) return IWS_ERR_ARGUMENT;
  in->joystick[0] = quantise_unit(x);
  in->joystick[1] = quantise_unit(y);
  return IWS_OK;
}

iws_status iwh_sim_fault(iwh_sim* sim, int robot_id, int channel, iwh_fault fault,
                         int32_t value) {
  Instance* in = find(sim, robot_id);
  if (!in || iwp_board_fault_channel(&in->faults, channel, (iwp_fault_kind)fault, value) != 0)
    return IWS_ERR_ARGUMENT;
  return IWS_OK;
}

iws_status iwh_sim_wheel_fault(iwh_sim* sim, int robot_id, int wheel, iwh_fault fault,
                               double fraction) {
  Instance* in = find(sim, robot_id);
  if (!in || iwp_board_fault_wheel(&in->faults, wheel, (iwp_fault_kind)fault, fraction) != 0)
    return IWS_ERR_ARGUMENT;
  return IWS_OK;
}

iws_status iwh_sim_motors(const iwh_sim* sim, int robot_id, float* left, float* right) {
  const Instance* in = find(sim, robot_id);
  if (!in) return IWS_ERR_ARGUMENT;
  if (left) *left = in->motors[0];
  if (right) *right = in->motors[1];
  return IWS_OK;
}

int iwh_sim_running(const iwh_sim* sim, int robot_id) {
  const Instance* in = find(sim, robot_id);
  return in && !in->done;
}

const iws_world* iwh_sim_world(const iwh_sim* sim) { return sim ? sim->world : nullptr; }
iws_world* iwh_sim_world_mutable(iwh_sim* sim) { return sim ? sim->world : nullptr; }
uint64_t iwh_sim_time_us(const iwh_sim* sim) {
  return sim ? sim->cycles * (uint64_t)sim->cycle_us : 0;
}

void iwh_sim_set_log(iwh_sim* sim, iwh_log_sink sink, void* user) {
  if (!sim) return;
  sim->sink = sink ? sink : default_sink;
  sim->sink_user = user;
}

// ---- the HAL, as firmware sees it (valid only while a firmware instance runs) ----

uint64_t iwh_time_us(void) {
  return g_current ? g_current->sim->cycles * (uint64_t)g_current->sim->cycle_us : 0;
}
uint32_t iwh_time_ms(void) { return (uint32_t)(iwh_time_us() / 1000); }
uint32_t iwh_cycle_us(void) { return g_current ? g_current->sim->cycle_us : 0; }

void iwh_motors(float left, float right) {
  if (!g_current) return;
  g_current->motors[0] = quantise_unit(left);
  g_current->motors[1] = quantise_unit(right);
}

int iwh_proximity_channels(void) { return g_current ? g_current->channels : 0; }

iwh_prox_kind iwh_proximity_kind(int ch) {
  if (!g_current || ch < 0 || ch >= g_current->channels) return IWH_PROX_SONAR_MM;
  return g_current->kinds[ch];
}

iwh_proximity iwh_proximity_read(int ch) {
  if (!g_current || ch < 0 || ch >= g_current->channels) return iwh_proximity{IWH_PROX_FAULT, 0};
  return g_current->readings[ch];
}

int32_t iwh_encoder(int wheel) {
  if (!g_current || wheel < 0 || wheel > 1) return 0;
  return (int32_t)g_current->ticks[wheel];
}

int iwh_bumper(void) {
  if (!g_current) return 0;
  return iws_world_robot_state(g_current->sim->world, g_current->robot_id)->collision;
}

void iwh_joystick(float* x, float* y) {
  if (x) *x = g_current ? g_current->joystick[0] : 0.0f;
  if (y) *y = g_current ? g_current->joystick[1] : 0.0f;
}

float iwh_param(const char* name, float fallback) {
  if (!g_current || !name) return fallback;
  auto it = g_current->params.find(name);
  return it == g_current->params.end() ? fallback : it->second;
}

void iwh_log(const char* fmt, ...) {
  if (!g_current) return;
  char line[512];
  va_list ap;
  va_start(ap, fmt);
  std::vsnprintf(line, sizeof line, fmt, ap);
  va_end(ap);
  iwh_sim* sim = g_current->sim;
  sim->sink(sim->sink_user, g_current->robot_id, iwh_time_us(), line);
}

void iwh_wait_cycle(void) {
  Instance* in = g_current;
  if (!in) return;
  swapcontext(&in->ctx, &in->sim->scheduler);
}

}  // extern "C"
