#pragma once
// The two error kinds every layer throws. They live at the bottom of the stack (the device layer) so that the
// drivers, the twin and the vision library share them without the drivers depending on the vision side.

#include <stdexcept>

namespace covis {

// Bad user input (files, images, parameters). The message is meant for the user as it is: it names the
// offending file or value and says what was expected.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An accelerator (board or twin) misbehaves: timeout, bus error, version mismatch. Callers that have a software
// fallback catch this one and fall back.
class DeviceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace covis
