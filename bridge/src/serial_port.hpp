// SPDX-License-Identifier: MIT
// A serial port set up for the chair's boards: raw bytes, 8 data bits, no parity, 1 stop bit
// (8N1), no flow control, at a standard baud rate. A pty accepts and keeps the settings but does
// not pace its bytes by them.
#pragma once
#include <string>

namespace iwb {

// The standard rates termios knows (50 ... 4000000); false for any other.
bool is_standard_baud(long baud);

// Sets fd (an open tty) to raw 8N1 at `baud`. False with *err naming the problem.
bool configure_serial(int fd, long baud, std::string* err);

}  // namespace iwb
