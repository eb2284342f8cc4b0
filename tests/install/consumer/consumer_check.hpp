#pragma once
// The checks of the consumer programs: each prints its verdict, and the program's exit code is
// 0 only when every one held.
#include <cstdio>

namespace consumer {

inline int failures = 0;

inline void check(bool ok, const char* what) {
  std::printf("%s: %s\n", ok ? "ok  " : "FAIL", what);
  if (!ok) ++failures;
}

inline int exit_code() { return failures == 0 ? 0 : 1; }

}  // namespace consumer
