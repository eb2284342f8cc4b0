// The C ABI's real-time half (seaforce_control.h): init from an image, reset, update. It is part
// of the freestanding control core, compiled for the drive's microcontroller as for the desktop:
// no allocation, no exception, no libm beyond sqrt.

#include "seaforce/c/seaforce_control.h"

#include <cstring>
#include <new>
#include <type_traits>
#include <variant>

#include "seaforce/control/controller_registry.hpp"
#include "seaforce/control/law_image.hpp"

namespace seaforce {
namespace {

/// What the C storage holds: any law controller, or none (monostate: not initialised).
struct StoredController {
  template <class... Laws>
  static std::variant<std::monostate, Laws...> variant_of(std::variant<Laws...>);
  using Variant = decltype(variant_of(std::declval<ControllerLaws::Variant>()));
  Variant law;
  std::uint32_t magic = kMagic;
  static constexpr std::uint32_t kMagic = 0x53464331u;  // "SFC1"
};

static_assert(sizeof(StoredController) <= SF_CONTROLLER_STORAGE_SIZE,
              "sf_controller's storage is too small for the largest law");
static_assert(alignof(StoredController) <= alignof(double),
              "sf_controller's storage is aligned for doubles only");
static_assert(SF_IMAGE_CAPACITY == kLawImageCapacity);
static_assert(static_cast<unsigned>(kStatusStateClamped) == SF_STATUS_STATE_CLAMPED);
static_assert(static_cast<unsigned>(kStatusSaturated) == SF_STATUS_SATURATED);
static_assert(static_cast<unsigned>(kStatusInvalidInput) == SF_STATUS_INVALID_INPUT);
static_assert(static_cast<unsigned>(kStatusSurfaceReset) == SF_STATUS_SURFACE_RESET);
static_assert(static_cast<unsigned>(kStatusOutsideBoundary) == SF_STATUS_OUTSIDE_BOUNDARY);
static_assert(static_cast<unsigned>(kStatusNonFiniteOutput) == SF_STATUS_NON_FINITE_OUTPUT);

/// The controller in the storage. Storage never initialised (or zeroed, as a C `static` is)
/// has no magic and is treated as holding no controller.
StoredController* stored(sf_controller* c) noexcept {
  auto* s = std::launder(reinterpret_cast<StoredController*>(c->storage.bytes));
  return s->magic == StoredController::kMagic ? s : nullptr;
}

StoredController* make_empty(sf_controller* c) noexcept {
  std::memset(c->storage.bytes, 0, sizeof c->storage.bytes);
  return new (c->storage.bytes) StoredController{};
}

sf_status to_status(ImageStatus s) noexcept {
  switch (s) {
    case ImageStatus::kOk:
      return SF_OK;
    case ImageStatus::kCorrupted:
      return SF_ERROR_CORRUPTED;
    case ImageStatus::kWrongLayout:
    case ImageStatus::kCapacityTooSmall:
      return SF_ERROR_WRONG_LAYOUT;
    case ImageStatus::kNotFinite:
      return SF_ERROR_NOT_FINITE;
  }
  return SF_ERROR_CORRUPTED;
}

LawImage law_image_of(const sf_image& image) noexcept {
  LawImage law;
  law.layout = image.layout;
  law.checksum = image.checksum;
  law.count = image.count;
  std::memcpy(law.values, image.values, sizeof law.values);
  return law;
}

/// Restores the law class at position `law` of ControllerLaws from the image.
template <std::size_t I = 0>
ImageStatus restore_law(StoredController& s, std::size_t law, const LawImage& image) noexcept {
  if constexpr (I < ControllerLaws::size) {
    if (law != I) return restore_law<I + 1>(s, law, image);
    using C = std::variant_alternative_t<I, ControllerLaws::Variant>;
    C controller{kUnconfigured};
    const ImageStatus status = restore_image(controller, image);
    if (status == ImageStatus::kOk) s.law.template emplace<I + 1>(controller);
    return status;
  } else {
    return ImageStatus::kWrongLayout;
  }
}

/// Calls f with the stored law controller, if any. By index and std::get_if rather than
/// std::visit, whose valueless-variant path would pull abort() into the firmware.
template <std::size_t I = 1, class F>
void with_law(StoredController::Variant& law, F&& f) noexcept {
  if constexpr (I < std::variant_size_v<StoredController::Variant>) {
    if (auto* c = std::get_if<I>(&law)) {
      f(*c);
    } else {
      with_law<I + 1>(law, f);
    }
  }
}

sf_output zero_output(std::uint16_t status) noexcept { return sf_output{0.0, kNaN, kNaN, status}; }

}  // namespace
}  // namespace seaforce

using namespace seaforce;

extern "C" {

uint32_t sf_abi_version(void) { return SF_ABI_VERSION; }

sf_status sf_controller_init(sf_controller* controller, const sf_image* image) {
  if (controller == nullptr) return SF_ERROR_NULL_ARGUMENT;
  StoredController* s = make_empty(controller);
  if (image == nullptr) return SF_ERROR_NULL_ARGUMENT;
  if (image->kind >= kControllerRegistry.size()) return SF_ERROR_UNKNOWN_KIND;
  const std::size_t law = kControllerRegistry[image->kind].law;
  return to_status(restore_law(*s, law, law_image_of(*image)));
}

void sf_controller_reset(sf_controller* controller) {
  if (controller == nullptr) return;
  if (StoredController* s = stored(controller)) {
    with_law(s->law, [](auto& c) noexcept { c.reset(); });
  }
}

sf_status sf_controller_update(sf_controller* controller, const sf_input* input,
                               sf_output* output) {
  sf_output out = zero_output(SF_STATUS_NOT_INITIALISED);
  sf_status status = SF_OK;
  StoredController* s = controller == nullptr ? nullptr : stored(controller);
  if (input == nullptr || controller == nullptr) {
    status = SF_ERROR_NULL_ARGUMENT;
  } else if (s != nullptr) {
    const ControllerInput in{input->tau_d,   input->tau_d_dot, input->tau_d_ddot, input->theta_m,
                             input->theta_h, input->omega_m,   input->omega_h,    input->alpha_h};
    with_law(s->law, [&](auto& c) noexcept {
      const ControllerOutput o = c.update(in);
      out = sf_output{o.tau_m, o.w, o.tau_r, o.status.flags};
    });
  }
  if (output != nullptr) *output = out;
  return output == nullptr ? SF_ERROR_NULL_ARGUMENT : status;
}

double sf_controller_period(const sf_controller* controller) {
  StoredController* s =
      controller == nullptr ? nullptr : stored(const_cast<sf_controller*>(controller));
  double period = 0.0;
  if (s != nullptr) with_law(s->law, [&](const auto& c) noexcept { period = c.dt(); });
  return period;
}

}  // extern "C"
