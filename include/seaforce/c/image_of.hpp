#pragma once
/// The C ABI's sf_image of a configured controller: its kind and its law's image
/// (law_image.hpp). Shared by the C ABI's desktop half and the processor-in-the-loop runs.

#include <cstdint>
#include <cstring>

#include "seaforce/c/seaforce_control.h"
#include "seaforce/control/any_controller.hpp"
#include "seaforce/control/law_image.hpp"

namespace seaforce {

[[nodiscard]] inline sf_image image_of(const AnyController& controller) noexcept {
  const LawImage law = controller.image();
  sf_image image{};
  image.kind = static_cast<std::uint32_t>(controller.kind());
  image.count = law.count;
  image.layout = law.layout;
  image.checksum = law.checksum;
  static_assert(sizeof image.values == sizeof law.values);
  std::memcpy(image.values, law.values, sizeof image.values);
  return image;
}

}  // namespace seaforce
