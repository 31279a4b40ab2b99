/* SPDX-License-Identifier: MIT */
/* A Ciber-Rato agent that behaves as the stock C client library (libRobSock) does, to test
 * iwsimd against it (tests/python/test_ciberrato_fidelity.py): it registers with
 * <Robot Name="CSample" Id="1"></Robot> and a NUL, takes the server's port from the Reply's
 * source, sizes its beacon arrays from the Reply's NBeacons and keeps a <BeaconSensor> only when
 * its Id fits them (so a server that says NBeacons="0" leaves it blind to beacons), then answers
 * every Measures with the same motor powers.
 *
 *   iwsim_ciber_agent HOST PORT CYCLES LEFT RIGHT
 *
 * One JSON line per Measures on stdout: {"time":T,"ir":[...],"compass":C,"beacons":N,
 * "ready":[0|1...],"beacon":["deg"|"NotVisible"...],"ignored":K}. Exit 0 after CYCLES Measures,
 * 1 when the server is silent for 5 s or refuses, 2 on bad arguments. */
#include <arpa/inet.h>
#include <errno.h>
#include <netinet/in.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#define MAX_DATAGRAM 4096 /* libRobSock's buffer */
#define MAX_IR 4
#define MAX_BEACONS 64

/* The value of attribute `name` in the element that starts at `el` (up to its '>'), or NULL. */
static const char* attribute(const char* el, const char* name, char* out, size_t cap) {
  const char* end = strchr(el, '>');
  size_t n = strlen(name);
  for (const char* p = el; p && (!end || p < end); p = strstr(p + 1, name)) {
    if (p > el && p[-1] == ' ' && strncmp(p, name, n) == 0 && p[n] == '=' && p[n + 1] == '"') {
      const char* v = p + n + 2;
      const char* q = strchr(v, '"');
      if (!q || (size_t)(q - v) >= cap) return NULL;
      memcpy(out, v, (size_t)(q - v));
      out[q - v] = '\0';
      return out;
    }
  }
  return NULL;
}

static int number(const char* text, long lo, long hi, long* out) {
  char* end = NULL;
  errno = 0;
  long v = strtol(text, &end, 10);
  if (errno || end == text || *end || v < lo || v > hi) return 0;
  *out = v;
  return 1;
}

int main(int argc, char** argv) {
  long port = 0, cycles = 0;
  if (argc != 6 || !number(argv[2], 1, 65535, &port) || !number(argv[3], 1, 1000000, &cycles)) {
    fprintf(stderr, "usage: iwsim_ciber_agent HOST PORT CYCLES LEFT RIGHT\n");
    return 2;
  }
  const char* left = argv[4];
  const char* right = argv[5];
  int fd = socket(AF_INET, SOCK_DGRAM, 0);
  struct sockaddr_in server;
  memset(&server, 0, sizeof server);
  server.sin_family = AF_INET;
  server.sin_port = htons((uint16_t)port);
  if (fd < 0 || inet_pton(AF_INET, argv[1], &server.sin_addr) != 1) {
    fprintf(stderr, "iwsim_ciber_agent: bad host %s\n", argv[1]);
    return 2;
  }
  struct timeval tv = {5, 0};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  static const char kRegister[] = "<Robot Name=\"CSample\" Id=\"1\"></Robot>";
  sendto(fd, kRegister, sizeof kRegister, 0, (struct sockaddr*)&server, sizeof server); /* with NUL */
  char buf[MAX_DATAGRAM + 1], v[64];
  struct sockaddr_in from;
  socklen_t len = sizeof from;
  ssize_t n = recvfrom(fd, buf, MAX_DATAGRAM, 0, (struct sockaddr*)&from, &len);
  if (n <= 0) return fprintf(stderr, "iwsim_ciber_agent: no reply\n"), 1;
  buf[n] = '\0';
  if (!strstr(buf, "Status=\"Ok\"")) return fprintf(stderr, "iwsim_ciber_agent: refused\n"), 1;
  long nbeacons = 0;
  const char* params = strstr(buf, "<Parameters");
  if (!params || !attribute(params, "NBeacons", v, sizeof v) || !number(v, 0, MAX_BEACONS, &nbeacons))
    return fprintf(stderr, "iwsim_ciber_agent: no NBeacons in the Reply\n"), 1;
  int ready[MAX_BEACONS];
  char beacon[MAX_BEACONS][16];
  char actions[256];
  snprintf(actions, sizeof actions, "<Actions LeftMotor=\"%s\" RightMotor=\"%s\"/>", left, right);
  for (long k = 0; k < cycles;) {
    n = recv(fd, buf, MAX_DATAGRAM, 0);
    if (n <= 0) return fprintf(stderr, "iwsim_ciber_agent: the server went quiet\n"), 1;
    buf[n] = '\0';
    if (strncmp(buf, "<Measures", 9) != 0) continue;
    ++k;
    double ir[MAX_IR] = {0};
    int ignored = 0;
    for (long b = 0; b < nbeacons; ++b) ready[b] = 0, strcpy(beacon[b], "");
    for (const char* e = strstr(buf, "<IRSensor"); e; e = strstr(e + 1, "<IRSensor")) {
      long id;
      if (attribute(e, "Id", v, sizeof v) && number(v, 0, MAX_IR - 1, &id) && attribute(e, "Value", v, sizeof v))
        ir[id] = atof(v);
    }
    for (const char* e = strstr(buf, "<BeaconSensor"); e; e = strstr(e + 1, "<BeaconSensor")) {
      long id;
      if (!attribute(e, "Id", v, sizeof v) || !number(v, 0, 1000, &id) || id >= nbeacons) {
        ++ignored; /* libRobSock has no slot for it */
        continue;
      }
      if (attribute(e, "Value", v, sizeof v) && strlen(v) < sizeof beacon[0]) {
        ready[id] = 1;
        strcpy(beacon[id], v);
      }
    }
    const char* sensors = strstr(buf, "<Sensors");
    const char* compass = sensors ? attribute(sensors, "Compass", v, sizeof v) : NULL;
    char time[32] = "0";
    attribute(buf, "Time", time, sizeof time);
    printf("{\"time\":%s,\"ir\":[%g,%g,%g,%g],\"compass\":%s,\"beacons\":%ld,\"ready\":[", time, ir[0],
           ir[1], ir[2], ir[3], compass ? compass : "null", nbeacons);
    for (long b = 0; b < nbeacons; ++b) printf("%s%d", b ? "," : "", ready[b]);
    printf("],\"beacon\":[");
    for (long b = 0; b < nbeacons; ++b) printf("%s\"%s\"", b ? "," : "", beacon[b]);
    printf("],\"ignored\":%d}\n", ignored);
    fflush(stdout);
    sendto(fd, actions, strlen(actions) + 1, 0, (struct sockaddr*)&from, sizeof from);
  }
  close(fd);
  return 0;
}
