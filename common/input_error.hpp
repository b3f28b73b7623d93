#pragma once
// Bad user input (a file, a field, a flag) is reported with an InputError naming what is wrong;
// each command's main() turns it into a message on stderr and exit code 2 (docs/DESIGN.md section
// 9).

#include <stdexcept>
#include <string>

namespace pe {

constexpr int kExitBadInput = 2;

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace pe
