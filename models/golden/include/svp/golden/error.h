#pragma once
#include <stdexcept>
#include <string>

namespace svp {
// Bad input or configuration: the message is one line naming the problem;
// the command line prints it and exits non-zero.
struct Error : std::runtime_error {
    using std::runtime_error::runtime_error;
};
}  // namespace svp
