#pragma once
// Exception types of libdes. Each carries enough to name the file, the place and the
// reason; only the command-line layer turns them into messages and exit codes.

#include <stdexcept>
#include <string>

namespace des {

/// Malformed or inconsistent input: a file that does not parse, a JSON value of the
/// wrong type, an undeclared state. `file` may be empty for in-memory input; `place` is
/// a JSON pointer ("/transitions/3/1") or a line ("line 12").
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string place, std::string reason);
  const std::string& file() const { return file_; }
  const std::string& place() const { return place_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_, place_, reason_;
};

/// A well-formed model that an operation cannot accept, e.g. a nondeterministic
/// automaton given to an operation defined for deterministic ones.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A resource bound set by the caller (a state limit) was reached.
class ResourceLimit : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The caller asked a long operation to stop (des/support/interrupt.h).
class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace des
