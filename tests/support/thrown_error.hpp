#pragma once

// What a call throws, as text: the tests' one way to assert on error messages.

#include <exception>
#include <string>

#include "fleet/core/diagnostic.hpp"

namespace fleet::testing {

/// The message of the `Error` (by default the InputError of bad input) that `call()` throws,
/// "unexpected exception: ..." for any other exception, or "no error" when nothing is thrown.
template <class Error = InputError, class Call>
std::string thrownError(Call&& call) {
  try {
    call();
  } catch (const Error& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("unexpected exception: ") + e.what();
  }
  return "no error";
}

}  // namespace fleet::testing
