#pragma once
/// Plain-text tables and number formatting for the human-readable output of `seaforce analyze`
/// and `seaforce sweep`. Header-only: the CLI's CMake compiles commands/*.cpp, not tools/.
///
///   TextTable table({"J_h [kg m^2]", "mu_g"});
///   table.add_row({display(1e-3), display(0.328)});
///   std::cout << table.render("  ");

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace seaforce::cli {

/// A number for people: `significant` digits (%g), "inf", "-inf", or "n/a" for NaN.
[[nodiscard]] inline std::string display(double value, int significant = 4) {
  if (std::isnan(value)) return "n/a";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[48];
  std::snprintf(buffer, sizeof(buffer), "%.*g", significant, value);
  return buffer;
}

/// Columns left-aligned to their widest cell, separated by two spaces.
class TextTable {
 public:
  explicit TextTable(std::vector<std::string> header) : header_(std::move(header)) {}

  void add_row(std::vector<std::string> cells) {
    cells.resize(header_.size());
    rows_.push_back(std::move(cells));
  }
  [[nodiscard]] std::size_t rows() const noexcept { return rows_.size(); }

  /// The header, then one line per row, each line starting with indent.
  [[nodiscard]] std::string render(const std::string& indent = "") const {
    std::vector<std::size_t> width(header_.size(), 0);
    auto widen = [&width](const std::vector<std::string>& cells) {
      for (std::size_t c = 0; c < cells.size(); ++c) width[c] = std::max(width[c], cells[c].size());
    };
    widen(header_);
    for (const auto& row : rows_) widen(row);
    std::string out;
    auto line = [&](const std::vector<std::string>& cells) {
      std::string text = indent;
      for (std::size_t c = 0; c < cells.size(); ++c) {
        text += cells[c];
        if (c + 1 < cells.size()) text += std::string(width[c] - cells[c].size() + 2, ' ');
      }
      while (!text.empty() && text.back() == ' ') text.pop_back();
      out += text + "\n";
    };
    line(header_);
    for (const auto& row : rows_) line(row);
    return out;
  }

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace seaforce::cli
