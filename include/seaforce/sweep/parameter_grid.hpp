#pragma once
/// The parameter grid of `seaforce sweep`: each `--param dotted.key=START:STOP:N[:log]` gives N
/// values from START to STOP inclusive, evenly spaced (or geometrically with `:log`), and the grid
/// is their cartesian product with the first --param outermost.
///
///   ParameterRange r = parse_parameter_range("human.stiffness=1:100:3:log");  // 1, 10, 100
///   SweepGrid grid({r});
///   grid.size();            // 3
///   grid.point(2)[0];       // 100

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace seaforce {

struct ParameterRange {
  std::string spec;  ///< the --param text as given, for messages
  std::string key;   ///< a numeric field of the scenario (field_table.hpp)
  double start = 0.0;
  double stop = 0.0;
  std::size_t points = 0;  ///< N >= 1
  bool logarithmic = false;
  bool integral = false;          ///< the field holds an integer: values are whole numbers
  std::vector<double> values;     ///< the N values, start first, stop exactly last
  std::vector<std::string> text;  ///< each value as the field table reads it back
};

/// Parses and checks one --param. Throws ConfigError naming the --param and the problem: an
/// unknown key (with the closest name), a field that is not a number, a malformed range, N = 0,
/// START != STOP with N = 1, a non-positive end of a log range, fractional values of an integer
/// field.
[[nodiscard]] ParameterRange parse_parameter_range(std::string_view spec);

/// The cartesian product of the ranges (one point, with no values, when there are none).
class SweepGrid {
 public:
  /// Throws ConfigError when a key appears twice.
  explicit SweepGrid(std::vector<ParameterRange> ranges);

  [[nodiscard]] const std::vector<ParameterRange>& ranges() const noexcept { return ranges_; }
  [[nodiscard]] std::size_t size() const noexcept { return size_; }
  /// Index of each range's value at grid point i < size(), the first range varying slowest.
  [[nodiscard]] std::vector<std::size_t> indices(std::size_t i) const;
  /// The values of grid point i, one per range.
  [[nodiscard]] std::vector<double> point(std::size_t i) const;

 private:
  std::vector<ParameterRange> ranges_;
  std::size_t size_ = 1;
};

}  // namespace seaforce
