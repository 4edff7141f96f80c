#pragma once

#include <stdexcept>
#include <string>

namespace covis {

// Thrown for bad user input (files, images, parameters). The message is meant for the user as it is:
// it names the offending file or value and says what was expected.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Thrown when an accelerator (board or twin) misbehaves: timeout, bus error, version mismatch.
// Callers that have a software fallback catch this one and fall back.
class DeviceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace covis
