#pragma once
/// How the reproduction writes numbers into its report, tables and run overrides.

#include <string>
#include <vector>

namespace seaforce::reproduce {

/// A torque in 1e-3 Nm with `digits` decimals, the paper's unit for errors; "n/a" when it is not
/// finite.
[[nodiscard]] std::string milli(double nm, int digits = 1);

/// A number as an override value or a run id takes it: six significant digits, no trailing zeros
/// ("0.05", "3.2").
[[nodiscard]] std::string plain(double value);

/// The overrides of a run separated by spaces, as on a command line.
[[nodiscard]] std::string joined(const std::vector<std::string>& overrides);

}  // namespace seaforce::reproduce
