#pragma once
/// Numbers for the JSON files the verbs write. JSON has no NaN or Inf, so a non-finite value is
/// written as a token; what a NaN stands for differs between files and is declared by the caller.

#include <nlohmann/json.hpp>

namespace seaforce::cli {

/// What a NaN means where it is written.
enum class NanMeaning {
  /// A computation gave NaN: written as the string "nan", so that a reader can tell it from null,
  /// which these files reserve for "not applicable" (metrics.json, sweep.json).
  kFailed,
  /// The quantity has no value here (a diverged sweep cell, an undefined margin): written as null
  /// (reproduce's summary.json, analyze's report).
  kNoValue,
};

/// Finite values as numbers, +Inf and -Inf as the strings "inf" and "-inf", NaN as `nan` says.
[[nodiscard]] nlohmann::json json_number(double value, NanMeaning nan = NanMeaning::kFailed);

}  // namespace seaforce::cli
