#include "seaforce/model/unilateral_contact.hpp"

#include "seaforce/core/config_error.hpp"

namespace seaforce {

UnilateralContact::UnilateralContact(const ContactParameters& parameters)
    : enabled_(parameters.enabled),
      position_(parameters.position),
      side_(parameters.side),
      stiffness_(parameters.stiffness),
      damping_(parameters.damping) {
  if (const auto error = parameters.validate()) throw ConfigError(*error);
}

}  // namespace seaforce
