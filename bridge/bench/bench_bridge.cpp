// SPDX-License-Identifier: MIT
// iwbridge-bench: the bridge's latency and throughput (a benchmark, not a test).
//
//   iwbridge-bench IWBRIDGE SCENARIO [--trips N] [--rounds R] [--stream-seconds S]
//
// 1. Round trips, pinned to one core and interleaved in rounds: a 32-byte request and its
//    32-byte answer through a raw pty echo (the baseline), and a MOTORS request answered by a
//    report set through `iwbridge --mode virtual --lockstep` (one world step each). Medians and
//    99th percentiles, and the bridge's added median.
// 2. A 1 kHz MOTORS stream into the real-time bridge for S seconds: sent against received.
#include <fcntl.h>
#include <sys/stat.h>
#include <poll.h>
#include <sched.h>
#include <signal.h>
#include <sys/wait.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "iwproto/protocol.h"

#include "options.hpp"

namespace {

double now() {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + t.tv_nsec * 1e-9;
}

pid_t spawn(const std::vector<std::string>& args, const char* out_path) {
  pid_t pid = fork();
  if (pid == 0) {
    if (out_path) {
      int fd = open(out_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
      dup2(fd, 1);
    }
    int null = open("/dev/null", O_WRONLY);
    dup2(null, 2);
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

int open_link(const std::string& link) {
  for (int i = 0; i < 200; ++i) {
    int fd = open(link.c_str(), O_RDWR | O_NOCTTY);
    if (fd >= 0) {
      struct termios t;
      tcgetattr(fd, &t);
      cfmakeraw(&t);
      tcsetattr(fd, TCSANOW, &t);
      return fd;
    }
    usleep(20000);
  }
  std::fprintf(stderr, "iwbridge-bench: %s did not appear\n", link.c_str());
  std::exit(1);
}

bool read_exact(int fd, uint8_t* buf, size_t n) {
  for (size_t got = 0; got < n;) {
    struct pollfd p = {fd, POLLIN, 0};
    if (poll(&p, 1, 2000) <= 0) return false;
    const ssize_t r = read(fd, buf + got, n - got);
    if (r <= 0) return false;
    got += (size_t)r;
  }
  return true;
}

struct Lockstep {
  int fd;
  iwp_decoder dec;
  bool status = false;
  uint16_t seq = 0;
  static void on(void* u, const iwp_msg* m) {
    if (m->type == IWP_STATUS) static_cast<Lockstep*>(u)->status = true;
  }
  bool send(uint8_t type) {
    iwp_msg m;
    std::memset(&m, 0, sizeof m);
    m.type = type;
    m.sequence = seq++;
    if (type == IWP_HELLO) m.u.hello.version_major = IWP_VERSION;
    if (type == IWP_MOTORS) m.u.motors.left = m.u.motors.right = 1000, m.u.motors.enable = 1;
    uint8_t f[IWP_MAX_FRAME];
    const size_t n = iwp_encode(&m, f, sizeof f);
    return write(fd, f, n) == (ssize_t)n;
  }
  bool until_status() {
    status = false;
    while (!status) {
      struct pollfd p = {fd, POLLIN, 0};
      if (poll(&p, 1, 2000) <= 0) return false;
      uint8_t buf[512];
      const ssize_t r = read(fd, buf, sizeof buf);
      if (r <= 0) return false;
      iwp_decoder_feed(&dec, buf, (size_t)r, on, this);
    }
    return true;
  }
};

double pct(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[(size_t)std::min<double>((double)v.size() - 1, p * (double)v.size())];
}

}  // namespace

int main(int argc, char** argv) {
  iwcli::Args args("iwbridge-bench",
                   "usage: iwbridge-bench IWBRIDGE SCENARIO [--trips 5000] [--rounds 3] "
                   "[--stream-seconds 60]\n"
                   "  a benchmark (figures, no pass or fail): the bridge's latency against a raw pty\n"
                   "  echo, and a 1 kHz stream\n",
                   {{"trips", true}, {"rounds", true}, {"stream-seconds", true}});
  if (!args.parse(argc - 1, argv + 1)) return args.exit_code();
  if (args.positional().size() != 2) return args.fail("needs IWBRIDGE and SCENARIO");
  const std::string bridge = args.positional()[0], scenario = args.positional()[1];
  long long trips_ll = 5000, rounds_ll = 3;
  double stream_s = 60;
  if (!args.integer("trips", 1, 100000000, &trips_ll) || !args.integer("rounds", 1, 1000, &rounds_ll) ||
      !args.real("stream-seconds", 0, 86400, &stream_s))
    return 2;
  const int trips = (int)trips_ll, rounds = (int)rounds_ll;
  cpu_set_t cpu;  // the client on core 1 (the servers float): as ECOSYSTEM.md advises
  CPU_ZERO(&cpu);
  CPU_SET(1, &cpu);
  sched_setaffinity(0, sizeof cpu, &cpu);
  const std::string dir = "/tmp/iwbridge-bench-" + std::to_string(getpid());
  mkdir(dir.c_str(), 0755);
  std::vector<double> echo_all, bridge_all;
  for (int r = 0; r < rounds; ++r) {
    const size_t echo0 = echo_all.size(), bridge0 = bridge_all.size();
    {  // the baseline
      const std::string link = dir + "/echo";
      pid_t pid = spawn({bridge, "--mode", "echo", "--pty", link}, nullptr);
      int fd = open_link(link);
      uint8_t req[32], ans[32];
      for (int i = 0; i < 32; ++i) req[i] = (uint8_t)(i + 1);
      for (int i = 0; i < trips + 200; ++i) {
        const double t0 = now();
        if (write(fd, req, 32) != 32 || !read_exact(fd, ans, 32)) break;
        if (i >= 200) echo_all.push_back((now() - t0) * 1e6);
      }
      close(fd);
      kill(pid, SIGTERM);
      waitpid(pid, nullptr, 0);
    }
    {  // through the bridge, lockstep
      const std::string link = dir + "/boards";
      pid_t pid = spawn({bridge, "--mode", "virtual", "--world", scenario, "--pty", link,
                         "--lockstep"}, "/dev/null");
      Lockstep c;
      c.fd = open_link(link);
      iwp_decoder_init(&c.dec);
      c.send(IWP_HELLO);
      c.until_status();
      for (int i = 0; i < trips + 200; ++i) {
        const double t0 = now();
        if (!c.send(IWP_MOTORS) || !c.until_status()) break;
        if (i >= 200) bridge_all.push_back((now() - t0) * 1e6);
      }
      close(c.fd);
      waitpid(pid, nullptr, 0);
    }
    const std::vector<double> e(echo_all.begin() + (long)echo0, echo_all.end());
    const std::vector<double> b(bridge_all.begin() + (long)bridge0, bridge_all.end());
    std::printf("round %d: echo median %.1f us p99 %.1f us | bridge median %.1f us p99 %.1f us\n",
                r + 1, pct(e, 0.5), pct(e, 0.99), pct(b, 0.5), pct(b, 0.99));
  }
  std::printf("round trips (%d rounds x %d): raw pty echo (32 B each way) median %.1f us, p99 %.1f "
              "us; iwbridge lockstep (MOTORS -> a world step -> report set) median %.1f us, p99 "
              "%.1f us; added median %.1f us\n",
              rounds, trips, pct(echo_all, 0.5), pct(echo_all, 0.99), pct(bridge_all, 0.5),
              pct(bridge_all, 0.99), pct(bridge_all, 0.5) - pct(echo_all, 0.5));
  if (stream_s > 0) {  // a 1 kHz stream into the real-time bridge
    const std::string link = dir + "/stream", out = dir + "/stream.json";
    pid_t pid = spawn({bridge, "--mode", "virtual", "--world", scenario, "--pty", link, "--json",
                       "--exit-on-hangup"}, out.c_str());
    Lockstep c;
    c.fd = open_link(link);
    iwp_decoder_init(&c.dec);
    c.send(IWP_HELLO);
    long sent = 1;
    const double t0 = now();
    double next = t0;
    while (now() - t0 < stream_s) {
      next += 0.001;
      while (now() < next) {
        struct pollfd p = {c.fd, POLLIN, 0};  // drain the reports meanwhile
        if (poll(&p, 1, 0) > 0) {
          uint8_t buf[4096];
          if (read(c.fd, buf, sizeof buf) <= 0) break;
        }
      }
      if (c.send(IWP_MOTORS)) ++sent;
    }
    usleep(300000);
    close(c.fd);
    waitpid(pid, nullptr, 0);
    long received = -1;
    if (FILE* f = std::fopen(out.c_str(), "r")) {
      char line[1024];
      if (std::fgets(line, sizeof line, f)) {
        const char* at = std::strstr(line, "\"frames\":");
        if (at) received = std::atol(at + 9);
      }
      std::fclose(f);
    }
    std::printf("1 kHz stream for %.0f s: %ld frames sent, %ld received by the bridge%s\n", stream_s,
                sent, received, received == sent ? " (none lost)" : " (LOST FRAMES)");
  }
  return 0;
}
