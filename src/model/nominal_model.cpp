#include "seaforce/model/nominal_model.hpp"

#include "seaforce/core/field_checks.hpp"

namespace seaforce {

std::optional<std::string> NominalModel::validate(const std::string& prefix) const {
  if (auto error = check_fields(*this, prefix)) return error->message();
  return std::nullopt;
}

}  // namespace seaforce
