#pragma once
// InputError: the one exception type for bad user input (file, pose, parameter); what() is one line.

#include <stdexcept>
#include <string>

namespace offroad::common {

/// Thrown for bad input. The message is a single line naming the file or value and the problem.
class InputError : public std::runtime_error {
public:
    explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

/// Thrown by long computations that poll a cancel flag when it was set.
class Cancelled : public std::runtime_error {
public:
    Cancelled() : std::runtime_error("cancelled") {}
};

}  // namespace offroad::common
