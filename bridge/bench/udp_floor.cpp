// SPDX-License-Identifier: MIT
// iwsimd-floor: the machine's floor under iwsimd's benchmark (a baseline, not a server).
//
//   iwsimd-floor --port P --cycle-ms N --cycles C --bytes B [--status-every K]
//
// It does what a real-time iwsimd cycle costs the kernel and nothing else: the same wake-up to
// the cycle's due time (clock_nanosleep, absolute), the same poll over the reception socket and
// one socket per agent, the same recvmmsg reads, and one datagram of B bytes (the size of the
// Measures iwsimd sent in the same run) to each agent from its own socket. No world, no XML.
// Agents register by sending anything to the port: the answer (`<Reply Status="Ok"/>`) comes
// from the agent's new socket, as with iwsimd, so tools/iwsimd_bench.py drives both alike.
// Its status lines and summary carry iwsimd's field names for what it measures (cpu_us,
// robot_cycles, period_error_p50_us, period_error_p99_us), so the bench reads both the same way.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "load_figures.hpp"
#include "wall_clock.hpp"
#include "options.hpp"

namespace {

using iwb::cpu_us;
using iwb::now_us;
using iwb::percentile;
using iwb::sleep_until_us;

struct Agent {
  int fd;
  sockaddr_in addr;
};

// Reads and drops what is waiting on fd, as iwsimd's drain does: recvmmsg in batches of 16.
void drain(int fd) {
  constexpr int kBatch = 16;
  static char buf[kBatch][8192];
  mmsghdr msgs[kBatch];
  iovec iov[kBatch];
  sockaddr_in from[kBatch];
  for (;;) {
    for (int k = 0; k < kBatch; ++k) {
      iov[k] = iovec{buf[k], sizeof buf[k]};
      msgs[k].msg_hdr = msghdr{};
      msgs[k].msg_hdr.msg_name = &from[k];
      msgs[k].msg_hdr.msg_namelen = sizeof from[k];
      msgs[k].msg_hdr.msg_iov = &iov[k];
      msgs[k].msg_hdr.msg_iovlen = 1;
    }
    const int got = recvmmsg(fd, msgs, kBatch, MSG_DONTWAIT, nullptr);
    if (got < kBatch) return;
  }
}

}  // namespace

int main(int argc, char** argv) {
  iwcli::Args args("iwsimd-floor",
                   "usage: iwsimd-floor --port P [--cycle-ms 50] [--cycles 100] [--bytes 300] "
                   "[--status-every K]\n"
                   "  the world server benchmark's floor: the same sockets, wake-ups and datagram\n"
                   "  sizes as iwsimd without a world (tools/iwsimd_bench.py runs it)\n",
                   {{"port", true}, {"cycle-ms", true}, {"cycles", true}, {"bytes", true},
                    {"status-every", true}});
  if (!args.parse(argc - 1, argv + 1)) return args.exit_code();
  if (!args.positional().empty()) return args.fail("unexpected argument '%s'", args.positional()[0]);
  long long port_ll = 0, cycle_ms_ll = 50, cycles_ll = 100, bytes_ll = 300, every_ll = 0;
  if (!args.integer("port", 1, 65535, &port_ll) || !args.integer("cycle-ms", 1, 60000, &cycle_ms_ll) ||
      !args.integer("cycles", 1, 1000000000, &cycles_ll) || !args.integer("bytes", 10, 8000, &bytes_ll) ||
      !args.integer("status-every", 0, 1000000000, &every_ll))
    return 2;
  if (!args.has("port")) return args.fail("--port is needed");
  const int port = (int)port_ll, cycle_ms = (int)cycle_ms_ll, bytes = (int)bytes_ll;
  const int status_every = (int)every_ll;
  const long cycles = (long)cycles_ll;
  sockaddr_in local{};
  local.sin_family = AF_INET;
  local.sin_addr.s_addr = htonl(INADDR_LOOPBACK);  // loopback only
  auto bound = [&](uint16_t p) {
    const int fd = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    sockaddr_in a = local;
    a.sin_port = htons(p);
    if (fd < 0 || bind(fd, (const sockaddr*)&a, sizeof a) != 0) {
      std::perror("iwsimd-floor: bind");
      std::exit(1);
    }
    return fd;
  };
  const int reception = bound((uint16_t)port);
  std::fprintf(stderr, "iwsimd-floor: listening on 127.0.0.1:%d\n", port);
  // A Measures-shaped datagram of the given size: the bench's agents answer what starts so.
  std::string measures = "<Measures Time=\"0\">";
  measures.resize((size_t)bytes - 1, ' ');
  std::vector<Agent> agents;
  std::vector<pollfd> fds;
  std::vector<int64_t> late;
  uint64_t robot_cycles = 0;
  const int64_t period = (int64_t)cycle_ms * 1000;
  int64_t next = now_us() + period;
  long cycle = 0;
  auto report = [&](FILE* to, const char* prefix) {
    std::fprintf(to,
                 "%s{\"cycles\":%ld,\"agents\":%zu,\"cpu_us\":%lld,\"robot_cycles\":%llu,"
                 "\"period_error_p50_us\":%lld,\"period_error_p99_us\":%lld}\n",
                 prefix, cycle, agents.size(), (long long)cpu_us(), (unsigned long long)robot_cycles,
                 (long long)percentile(late, 50), (long long)percentile(late, 99));
  };
  for (; cycle < cycles; ++cycle) {
    sleep_until_us(next);
    const int64_t now = now_us();
    late.push_back(now - next);
    next += period;
    if (next < now) next = now + period;
    fds.clear();
    fds.push_back({reception, POLLIN, 0});
    for (const Agent& a : agents) fds.push_back({a.fd, POLLIN, 0});
    if (poll(fds.data(), fds.size(), 0) > 0) {
      for (size_t i = 0; i < agents.size(); ++i)
        if (fds[i + 1].revents & POLLIN) drain(agents[i].fd);
      // Registrations: a new agent per datagram on the port.
      char buf[2048];
      sockaddr_in from{};
      socklen_t len = sizeof from;
      while ((fds[0].revents & POLLIN) &&
             recvfrom(reception, buf, sizeof buf, MSG_DONTWAIT, (sockaddr*)&from, &len) >= 0) {
        Agent a{bound(0), from};
        connect(a.fd, (const sockaddr*)&a.addr, sizeof a.addr);  // as iwsimd's agent sockets are
        static const char kOk[] = "<Reply Status=\"Ok\"/>";
        send(a.fd, kOk, sizeof kOk, 0);
        agents.push_back(a);
        len = sizeof from;
      }
    }
    if (status_every > 0 && cycle > 0 && cycle % status_every == 0) report(stderr, "iwsimd-floor: status ");
    for (const Agent& a : agents)
      send(a.fd, measures.c_str(), measures.size() + 1, 0);
    robot_cycles += agents.size();
  }
  report(stdout, "");
  for (const Agent& a : agents) close(a.fd);
  close(reception);
  return 0;
}
