// Error types of slidebeam: one hierarchy, thrown through the whole chain (scene,
// model, solvers) and caught once, where a run ends (Model::run, the CLI), which maps
// them to a run status and an exit code (apps/run.h).
//
//   Error                      base of everything slidebeam throws on purpose
//   ├─ InputError              bad input: exit 2; may carry its location
//   └─ NumericalError          the solution failed at a time t: exit 3
//       ├─ ConvergenceError    Newton did not converge (with its iteration record)
//       └─ SingularMatrixError a factorization hit a zero pivot (with the unknown)
//   PreconditionError          a programming error of a C++ caller (std::logic_error)
#pragma once
#include <cxxabi.h>

#include <cstdlib>
#include <limits>
#include <new>
#include <stdexcept>
#include <string>
#include <typeinfo>

namespace slidebeam {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Bad input: a scene, a parameter or an argument that cannot be used. Exit code 2.
/// The message is formatted as `file:line: <tag> '<name>': <what is wrong>` whenever a
/// location is known; located() says whether it is (the scene layer then adds none).
class InputError : public Error {
 public:
  explicit InputError(const std::string& what) : Error(what) {}
  /// An error whose message already starts with its file and line.
  static InputError atLocation(const std::string& what) {
    InputError e(what);
    e.located_ = true;
    return e;
  }
  /// An error raised by the model component `component` (its name) while the system
  /// was being built or started, before any location was known: Model::located() gives
  /// it the file and line of the scene element that made the component.
  static InputError inComponent(const std::string& component, const std::string& what) {
    InputError e(what);
    e.component_ = component;
    return e;
  }
  bool located() const { return located_; }
  /// The component that raised it, or "".
  const std::string& component() const { return component_; }

 private:
  bool located_ = false;
  std::string component_;
};

/// Failure of the numerical solution (Newton, singular matrix, NaN, collapsed domain).
/// Exit code 3. `time` is the simulation time [s] at which it happened (NaN: not known
/// where it was thrown; withTime() adds it on the way up).
class NumericalError : public Error {
 public:
  explicit NumericalError(const std::string& what, double time = std::numeric_limits<double>::quiet_NaN())
      : Error(what), time_(time) {}
  double time() const { return time_; }

 private:
  double time_;
};

/// What Newton's method did before it gave up: iterations used, the last increment
/// (weighted norm), the max-norm of the last residual and the unified index of its
/// largest entry (-1 if none).
struct NewtonRecord {
  int iterations = 0;
  double increment = 0, residual = 0;
  int worstIndex = -1;
};

/// Newton did not converge. The message says why ("Newton diverges ..."); record()
/// says how far it got. Load stepping and step halving catch this type to retry.
class ConvergenceError : public NumericalError {
 public:
  ConvergenceError(const std::string& why, NewtonRecord rec, double time = std::numeric_limits<double>::quiet_NaN())
      : NumericalError(why, time), why_(why), rec_(rec) {}
  const std::string& why() const { return why_; }
  const NewtonRecord& record() const { return rec_; }

 private:
  std::string why_;
  NewtonRecord rec_;
};

/// A factorization found a (numerically) singular matrix. `column` is the unknown whose
/// pivot vanished, or -1 if not known.
class SingularMatrixError : public NumericalError {
 public:
  SingularMatrixError(const std::string& what, int column) : NumericalError(what), column_(column) {}
  int column() const { return column_; }

 private:
  int column_;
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

/// What describe() says of std::bad_alloc; a constant, so that a handler can print it
/// without allocating.
inline constexpr const char* kOutOfMemory =
    "out of memory: the model needs more memory than this process may use (std::bad_alloc)";

/// "what (its class)" for an exception that is not one of slidebeam's own: where a run
/// ends on an unexpected error, the message names what was thrown.
inline std::string describe(const std::exception& e) {
  if (dynamic_cast<const std::bad_alloc*>(&e)) return kOutOfMemory;
  int status = 0;
  char* name = abi::__cxa_demangle(typeid(e).name(), nullptr, nullptr, &status);
  const std::string cls = status == 0 && name ? name : typeid(e).name();
  std::free(name);
  return std::string(e.what()) + " (" + cls + ")";
}

}  // namespace slidebeam
