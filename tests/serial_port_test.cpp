// SPDX-License-Identifier: MIT
// The boards' serial settings (bridge/src/serial_port.hpp) on a real pty: what the bridge sets is
// what the tty then holds.
#include <catch2/catch.hpp>
#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <string>

#include "serial_port.hpp"

namespace {

struct PtyPair {
  int master = -1, slave = -1;
  PtyPair() { REQUIRE(openpty(&master, &slave, nullptr, nullptr, nullptr) == 0); }
  ~PtyPair() {
    close(slave);
    close(master);
  }
};

}  // namespace

TEST_CASE("serial: the boards' tty is raw 8N1 at the asked rate", "[serial]") {
  for (long baud : {9600L, 57600L, 115200L, 921600L}) {
    PtyPair p;
    std::string err;
    REQUIRE(iwb::configure_serial(p.slave, baud, &err));
    struct termios t;
    REQUIRE(tcgetattr(p.slave, &t) == 0);
    const speed_t want = baud == 9600 ? B9600 : baud == 57600 ? B57600 : baud == 115200 ? B115200 : B921600;
    CHECK(cfgetospeed(&t) == want);
    CHECK(cfgetispeed(&t) == want);
    CHECK((t.c_cflag & CSIZE) == CS8);
    CHECK((t.c_cflag & (PARENB | CSTOPB | CRTSCTS)) == 0);
    CHECK((t.c_cflag & (CLOCAL | CREAD)) == (CLOCAL | CREAD));
    CHECK((t.c_lflag & (ICANON | ECHO | ISIG)) == 0);
    CHECK((t.c_iflag & (IXON | IXOFF | ICRNL)) == 0);
    CHECK((t.c_oflag & OPOST) == 0);
  }
}

TEST_CASE("serial: a rate termios does not know, or a file that is no tty, is refused", "[serial]") {
  CHECK(iwb::is_standard_baud(115200));
  CHECK_FALSE(iwb::is_standard_baud(12345));
  CHECK_FALSE(iwb::is_standard_baud(0));
  PtyPair p;
  std::string err;
  CHECK_FALSE(iwb::configure_serial(p.slave, 12345, &err));
  CHECK(err.find("12345 baud is not a standard rate") != std::string::npos);
  const int fd = open("/dev/null", O_RDWR);
  REQUIRE(fd >= 0);
  CHECK_FALSE(iwb::configure_serial(fd, 115200, &err));
  CHECK(err.find("not a serial port") != std::string::npos);
  close(fd);
}
