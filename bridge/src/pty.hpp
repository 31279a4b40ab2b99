// SPDX-License-Identifier: MIT
// The pseudo-tty the control software opens as if it were the chair's boards.
#pragma once
#include <string>

namespace iwb {

struct Pty {
  int master = -1;
  std::string slave_name;  // /dev/pts/N
  std::string link;        // the stable path given on the command line ("" for none)
};

// Opens a raw pty and, when `link` is not empty, a symlink to its slave. False with *err set.
bool pty_open(Pty* p, const std::string& link, std::string* err);
void pty_close(Pty* p);  // closes the master and removes the link

}  // namespace iwb
