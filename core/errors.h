// Error types of slidebeam. Each carries what the user needs to find the problem;
// the command-line program maps them to exit codes (see apps/main.cpp).
#pragma once
#include <stdexcept>
#include <string>

namespace slidebeam {

/// Bad input: a scene, a parameter or an argument that cannot be used. Exit code 2.
/// The message is already formatted as `file:line: <tag> '<name>': <what is wrong>`
/// whenever a location is known.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Failure of the numerical solution (Newton, singular matrix, NaN, collapsed domain).
/// Exit code 3. `time` is the simulation time [s] at which it happened.
class NumericalError : public std::runtime_error {
 public:
  NumericalError(const std::string& what, double time) : std::runtime_error(what), time_(time) {}
  double time() const { return time_; }

 private:
  double time_;
};

/// Violated precondition of a C++ API call (a programming error of the caller).
class PreconditionError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

/// Throws PreconditionError with `message` unless `condition` holds.
inline void require(bool condition, const std::string& message) {
  if (!condition) throw PreconditionError(message);
}

}  // namespace slidebeam
