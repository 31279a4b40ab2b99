// SPDX-License-Identifier: MIT
// Command-line options for the project's programs (iwsim's sub-commands, iwbridge, iwsimd):
// getopt_long underneath, --help (usage on
// stdout, exit 0) and --version for every command, strict numbers (all of the text, inside a
// range), and one message form: "PROG: --option VALUE: what is wrong" then the usage.
#pragma once
#include <string>
#include <vector>

namespace iwcli {

struct Option {
  const char* name;  // long name without the dashes
  bool takes_value;
};

class Args {
 public:
  Args(const char* prog, const char* usage, std::vector<Option> options);

  // Reads argv (the command's own arguments). False when the caller should return exit_code():
  // 0 after --help or --version, 2 after a bad option (the message is already printed).
  bool parse(int argc, char** argv);
  int exit_code() const { return exit_code_; }

  bool has(const char* name) const;
  const char* value(const char* name) const;                // the last given, or nullptr
  std::vector<const char*> values(const char* name) const;  // every one, in order
  const std::vector<const char*>& positional() const { return positional_; }

  // A value read whole and within [lo, hi]; false (message printed, exit code 2) otherwise.
  // Absent options leave *out unchanged and return true.
  bool integer(const char* name, long long lo, long long hi, long long* out);
  bool unsigned64(const char* name, unsigned long long* out);
  bool real(const char* name, double lo, double hi, double* out);

  // Prints "PROG: MESSAGE" and the usage on stderr; returns 2 (the exit code).
  int fail(const char* fmt, ...)
#if defined(__GNUC__)
      __attribute__((format(printf, 2, 3)))
#endif
      ;

 private:
  std::string prog_, usage_;
  std::vector<Option> options_;
  std::vector<std::pair<int, const char*>> given_;  // option index, value
  std::vector<const char*> positional_;
  int exit_code_ = 0;
  int index_of(const char* name) const;
};

}  // namespace iwcli
