#pragma once
#include <stdexcept>
#include <string>

namespace svp {
// Bad input or configuration: the message is one line naming the problem;
// the command line prints it and exits non-zero. Messages quote user text
// (keys, values, paths), so control characters in it are shown escaped
// (\r, \n, \xNN): a key holding a newline cannot turn the one line into two
// (fuzz/regressions/set/carriage-return-in-key, issue 11).
std::string one_line(const std::string& s);

struct Error : std::runtime_error {
    explicit Error(const std::string& what) : std::runtime_error(one_line(what)) {}
    explicit Error(const char* what) : Error(std::string(what)) {}
};
}  // namespace svp
