// Checks that a read refuses its input with an InputError at the expected place.
#pragma once

#include <catch2/catch.hpp>
#include <functional>
#include <string>

#include "common/input_error.h"

namespace amr::test {

// Runs `read` and checks it throws InputError at `where` (file, line, field), its "expected" half
// containing `expected`.
inline void refusedAt(const std::function<void()>& read, const InputLocation& where,
                      const std::string& expected) {
  INFO("expected a refusal at line " << where.line << ", field '" << where.field << "'");
  try {
    read();
  } catch (const InputError& e) {
    CHECK(e.where().file == where.file);
    CHECK(e.where().line == where.line);
    CHECK(e.where().field == where.field);
    CHECK_THAT(e.expected(), Catch::Contains(expected));
    return;
  }
  FAIL("not refused: " << where.field << " (line " << where.line << ")");
}

}  // namespace amr::test
