// SPDX-License-Identifier: MIT
#include "serial_port.hpp"

#include <termios.h>

#include <cerrno>
#include <cstring>

namespace iwb {
namespace {

struct Rate {
  long baud;
  speed_t code;
};

constexpr Rate kRates[] = {
    {50, B50},         {75, B75},         {110, B110},       {134, B134},       {150, B150},
    {200, B200},       {300, B300},       {600, B600},       {1200, B1200},     {1800, B1800},
    {2400, B2400},     {4800, B4800},     {9600, B9600},     {19200, B19200},   {38400, B38400},
    {57600, B57600},   {115200, B115200}, {230400, B230400}, {460800, B460800}, {500000, B500000},
    {576000, B576000}, {921600, B921600}, {1000000, B1000000}, {1152000, B1152000},
    {1500000, B1500000}, {2000000, B2000000}, {2500000, B2500000}, {3000000, B3000000},
    {3500000, B3500000}, {4000000, B4000000},
};

bool code_of(long baud, speed_t* code) {
  for (const Rate& r : kRates)
    if (r.baud == baud) return *code = r.code, true;
  return false;
}

}  // namespace

bool is_standard_baud(long baud) {
  speed_t code;
  return code_of(baud, &code);
}

bool configure_serial(int fd, long baud, std::string* err) {
  speed_t code;
  if (!code_of(baud, &code)) {
    *err = std::to_string(baud) + " baud is not a standard rate (9600, 19200, 38400, 57600, 115200, ...)";
    return false;
  }
  struct termios t;
  if (tcgetattr(fd, &t) != 0) {
    *err = std::string("not a serial port: ") + std::strerror(errno);
    return false;
  }
  cfmakeraw(&t);  // 8 data bits, no parity, no echo, no line editing
  t.c_cflag &= (tcflag_t) ~(PARENB | CSTOPB | CSIZE | CRTSCTS);
  t.c_cflag |= CS8 | CLOCAL | CREAD;
  t.c_iflag &= (tcflag_t) ~(IXON | IXOFF | IXANY);
  t.c_cc[VMIN] = 1;
  t.c_cc[VTIME] = 0;
  if (cfsetispeed(&t, code) != 0 || cfsetospeed(&t, code) != 0 || tcsetattr(fd, TCSANOW, &t) != 0) {
    *err = "cannot set " + std::to_string(baud) + " baud 8N1: " + std::strerror(errno);
    return false;
  }
  return true;
}

}  // namespace iwb
