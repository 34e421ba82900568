#pragma once

#include <stdexcept>
#include <string>

namespace semcollapse {

/// Bad input: a file, an array or a parameter the user can fix. Its message
/// is one line meant for the user.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The run was cancelled through Progress::cancel().
struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("cancelled") {}
};

}  // namespace semcollapse
