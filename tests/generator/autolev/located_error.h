// Test support: a call that must stop with a ModelError at a given place ("file:line:col"),
// saying a given thing.
#pragma once

#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "kanegen/gen/spec.h"

namespace kanegen::gen::testing {

inline void expect_located_error(const std::function<void()>& call, const std::string& where, const std::string& what) {
  try {
    call();
    ADD_FAILURE() << "no error; expected " << where << ": " << what;
  } catch (const ModelError& e) {
    EXPECT_EQ(e.where().str(), where) << e.what();
    EXPECT_NE(e.what_only().find(what), std::string::npos) << e.what();
  }
}

}  // namespace kanegen::gen::testing
