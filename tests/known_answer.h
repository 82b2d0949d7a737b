#pragma once
// Known-answer checks for the test fixtures and generators that run outside GoogleTest (the toy
// world's drive, the sample archive writer). Always active, unlike assert() under NDEBUG.
#include <stdexcept>
#include <string>

namespace steadymap::test {

/// Throws std::logic_error("expected ...") when the known answer does not hold.
inline void assert_known_answer(bool holds, const std::string& expected_and_found) {
  if (!holds) throw std::logic_error("known answer failed: " + expected_and_found);
}

}  // namespace steadymap::test
