#pragma once
/// Checks of the library's own invariants and of its callers' preconditions. User input is not
/// checked with these: Validator and ConfigError reject it naming the field, value and range.
///
///   SEAFORCE_DEMAND(cond, message)  always armed, in every build. When cond is false, throws
///                                   InvariantError "<file>:<line>: <cond> failed: <message>".
///                                   For configuration-time code (constructors, configure(),
///                                   set-up); never inside update() or any noexcept function,
///                                   where the throw would end the program in std::terminate.
///   SEAFORCE_ASSERT(cond)           debug builds only (NDEBUG not defined): prints
///                                   "<file>:<line>: <cond> failed" and aborts. In a release
///                                   build cond is compiled but not evaluated, so it costs
///                                   nothing in the real-time path.
///
/// SEAFORCE_DEMAND throws rather than aborts because its checks run while a simulation, a
/// controller or a run is being set up from Python or the CLI, before any state is committed: an
/// exception reaches the user as a Python exception or the CLI's one error line and exit code,
/// where an abort would take the interpreter down and lose the message.
///
///   SEAFORCE_DEMAND(engine != nullptr, "SimulatedSea needs a plant engine");
///   SEAFORCE_ASSERT(substeps > 0);

#include <stdexcept>
#include <string>
#include <string_view>

namespace seaforce {

/// A broken invariant or precondition of the library (a programming error, not a bad input).
class InvariantError : public std::logic_error {
 public:
  explicit InvariantError(const std::string& what) : std::logic_error(what) {}
};

namespace detail {
[[noreturn]] void demand_failed(const char* condition, std::string_view message, const char* file,
                                int line);
[[noreturn]] void assert_failed(const char* condition, const char* file, int line) noexcept;
}  // namespace detail

}  // namespace seaforce

#define SEAFORCE_DEMAND(cond, message)                                                    \
  do {                                                                                    \
    if (!(cond)) ::seaforce::detail::demand_failed(#cond, (message), __FILE__, __LINE__); \
  } while (false)

#ifdef NDEBUG
#define SEAFORCE_ASSERT(cond) static_cast<void>(sizeof(!(cond)))
#else
#define SEAFORCE_ASSERT(cond)                                                  \
  do {                                                                         \
    if (!(cond)) ::seaforce::detail::assert_failed(#cond, __FILE__, __LINE__); \
  } while (false)
#endif
