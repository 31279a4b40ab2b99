// SPDX-License-Identifier: MIT
#include "pty.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace iwb {

namespace {

// The link may replace only a link to a pty (a bridge's, left behind): never a file, a folder or a
// link to anything else that happens to have the name.
bool may_replace(const std::string& link, std::string* err) {
  struct stat st;
  if (lstat(link.c_str(), &st) != 0) return true;  // nothing there
  if (S_ISLNK(st.st_mode)) {
    char target[256];
    const ssize_t n = readlink(link.c_str(), target, sizeof target - 1);
    if (n > 0) {
      target[n] = 0;
      if (!std::strncmp(target, "/dev/pts/", 9)) return true;
    }
  }
  *err = link + ": exists and is not a link to a pty: refusing to replace it";
  return false;
}

}  // namespace

bool pty_open(Pty* p, const std::string& link, std::string* err) {
  if (!link.empty() && !may_replace(link, err)) return false;
  int master = -1, slave = -1;
  char name[128];
  if (openpty(&master, &slave, name, nullptr, nullptr) != 0) {
    *err = std::string("openpty: ") + std::strerror(errno);
    return false;
  }
  // Raw on both ends (setting the master sets the slave): a fresh pty is cooked, and would eat
  // or rewrite bytes such as 0x03, 0x0D, 0x11.
  struct termios t;
  tcgetattr(slave, &t);
  cfmakeraw(&t);
  tcsetattr(slave, TCSANOW, &t);
  // The bridge does not keep the slave open: the master then sees the control software hang up
  // (EIO) when it closes its end.
  close(slave);
  fcntl(master, F_SETFL, fcntl(master, F_GETFL) | O_NONBLOCK);
  p->master = master;
  p->slave_name = name;
  p->link = link;
  if (!link.empty()) {
    unlink(link.c_str());
    if (symlink(name, link.c_str()) != 0) {
      *err = link + ": cannot link to " + name + ": " + std::strerror(errno);
      close(master);
      p->master = -1;
      return false;
    }
  }
  return true;
}

void pty_close(Pty* p) {
  if (p->master >= 0) close(p->master);
  p->master = -1;
  if (!p->link.empty()) unlink(p->link.c_str());
}

}  // namespace iwb
