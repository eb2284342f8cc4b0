#pragma once
/// A configured law as a flat list of numbers, so that a controller configured on the host runs
/// on a target that has none of the host's configuration code.
///
/// configure() validates the parameters, resolves the automatic ones and computes the
/// coefficients of the law's building blocks (a resonator's biquad, a filter's pole) with the
/// host's libm. A microcontroller's libm rounds exp() and tan() differently in the last bit, so
/// configuring there would not give the same law. The image carries every number configure()
/// left in the controller: the resolved parameters, the period and each building block's
/// coefficients, in the order of the controller's visit_configuration(). Restoring it on the
/// target gives a controller whose update() is bit for bit the host's (docs/embedded.md).
///
///   LawImage image = save_image(host_controller);          // host, after configure()
///   IntegralSlidingModeController target_controller;
///   bool ok = restore_image(target_controller, image);     // target: noexcept, no validation
///
/// An image names its layout: a hash of the law's class name and of every field name in visit
/// order, so that an image restored into another law, or into a build whose declarations
/// changed, is refused rather than read into the wrong fields. A checksum over the values
/// refuses an image corrupted in flash or in transit. Header only, freestanding: no allocation,
/// no exception, no libm.

#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <type_traits>

#include "seaforce/core/field_spec.hpp"

namespace seaforce {

/// The most numbers any law's image holds (tests check every registry kind fits).
inline constexpr std::size_t kLawImageCapacity = 64;

struct LawImage {
  std::uint64_t layout = 0;    ///< hash of the law's name and its field names, in visit order
  std::uint64_t checksum = 0;  ///< hash of the values' bits
  std::uint32_t count = 0;     ///< numbers in use, <= kLawImageCapacity
  double values[kLawImageCapacity] = {};
};

namespace law_image_detail {

inline constexpr std::uint64_t kFnvOffset = 14695981039346656037ull;
inline constexpr std::uint64_t kFnvPrime = 1099511628211ull;

[[nodiscard]] constexpr std::uint64_t mix_byte(std::uint64_t hash, unsigned char byte) noexcept {
  return (hash ^ byte) * kFnvPrime;
}
/// The name and a separator, so that "ab"+"c" and "a"+"bc" differ.
[[nodiscard]] constexpr std::uint64_t mix_name(std::uint64_t hash, std::string_view name) noexcept {
  for (const char c : name) hash = mix_byte(hash, static_cast<unsigned char>(c));
  return mix_byte(hash, '/');
}
[[nodiscard]] constexpr std::uint64_t mix_value(std::uint64_t hash, double value) noexcept {
  const auto bits = std::bit_cast<std::uint64_t>(value);
  for (int shift = 0; shift < 64; shift += 8) {
    hash = mix_byte(hash, static_cast<unsigned char>(bits >> shift));
  }
  return hash;
}
[[nodiscard]] inline std::uint64_t checksum(const LawImage& image) noexcept {
  std::uint64_t hash = kFnvOffset;
  for (std::uint32_t i = 0; i < image.count && i < kLawImageCapacity; ++i) {
    hash = mix_value(hash, image.values[i]);
  }
  return hash;
}

/// A number as the image stores it: doubles as they are, bools, integers and enums exactly
/// (every one of them is far below 2^53).
template <class T>
[[nodiscard]] constexpr double to_number(const T& value) noexcept {
  if constexpr (std::is_enum_v<T>) {
    return static_cast<double>(static_cast<std::underlying_type_t<T>>(value));
  } else {
    return static_cast<double>(value);
  }
}
template <class T>
[[nodiscard]] constexpr T from_number(double number) noexcept {
  if constexpr (std::is_enum_v<T>) {
    return static_cast<T>(static_cast<std::underlying_type_t<T>>(number));
  } else if constexpr (std::is_same_v<T, bool>) {
    return number != 0.0;
  } else {
    return static_cast<T>(number);
  }
}

/// The walk of one section of a controller's visit_configuration(), shared by every walker so
/// that they all see the numbers in the same order: a building block (its own
/// visit_configuration()) or a parameter struct (its visit_preset(), then its visit(), the order
/// in which a kind's preset decides which fields the rest declares).
template <class Walker, class T>
void walk_section(Walker& walker, T& object) {
  if constexpr (requires { object.visit_configuration(walker); }) {
    object.visit_configuration(walker);
  } else {
    if constexpr (requires { object.visit_preset(walker); }) object.visit_preset(walker);
    object.visit(walker);
  }
}

/// Walks a controller's visit_configuration() (walk_section()). `Store` writes each field's
/// number into the image or reads it back.
template <bool Store>
class Walker {
 public:
  using Image = std::conditional_t<Store, LawImage, const LawImage>;
  Walker(Image& image, std::string_view law_name) noexcept : image_(image) {
    layout_ = mix_name(kFnvOffset, law_name);
  }

  template <class T>
  void field(std::string_view name, T& value, const FieldSpec& /*spec*/ = {}) noexcept {
    layout_ = mix_name(layout_, name);
    if (next_ >= kLawImageCapacity) {
      overflow_ = true;
      return;
    }
    if constexpr (Store) {
      image_.values[next_] = to_number(value);
    } else {
      value = from_number<T>(image_.values[next_]);
    }
    ++next_;
  }

  template <class T>
  void section(std::string_view name, T& object) noexcept {
    layout_ = mix_name(layout_, name);
    walk_section(*this, object);
    layout_ = mix_name(layout_, "..");
  }

  [[nodiscard]] std::uint64_t layout() const noexcept { return layout_; }
  [[nodiscard]] std::uint32_t count() const noexcept { return static_cast<std::uint32_t>(next_); }
  [[nodiscard]] bool overflow() const noexcept { return overflow_; }

 private:
  Image& image_;
  std::uint64_t layout_;
  std::size_t next_ = 0;
  bool overflow_ = false;
};

/// One number of a law's image, as describe_image() reports it.
struct ImageField {
  std::uint32_t index = 0;                 ///< its place in LawImage::values
  std::span<const std::string_view> path;  ///< enclosing sections, then its name
  double value = 0.0;                      ///< the number the image stores
  const FieldSpec* spec = nullptr;         ///< unit, range and meaning as declared
};

/// Walks visit_configuration() as Walker does, reporting each field to on_field(ImageField).
template <class OnField>
class Describer {
 public:
  static constexpr std::size_t kMaxDepth = 8;
  explicit Describer(OnField& on_field) noexcept : on_field_(on_field) {}

  template <class T>
  void field(std::string_view name, T& value, const FieldSpec& spec = {}) {
    if (depth_ >= kMaxDepth) {
      overflow_ = true;
      return;
    }
    path_[depth_] = name;
    ImageField described;
    described.index = next_++;
    described.path = std::span<const std::string_view>(path_, depth_ + 1);
    described.value = to_number(value);
    described.spec = &spec;
    on_field_(static_cast<const ImageField&>(described));
  }

  template <class T>
  void section(std::string_view name, T& object) {
    if (depth_ >= kMaxDepth) {
      overflow_ = true;
      return;
    }
    path_[depth_++] = name;
    walk_section(*this, object);
    --depth_;
  }

  [[nodiscard]] std::uint32_t count() const noexcept { return next_; }
  [[nodiscard]] bool overflow() const noexcept { return overflow_; }

 private:
  OnField& on_field_;
  std::string_view path_[kMaxDepth] = {};
  std::size_t depth_ = 0;
  std::uint32_t next_ = 0;
  bool overflow_ = false;
};

}  // namespace law_image_detail

using law_image_detail::ImageField;

/// Calls on_field(const ImageField&) for every number of the controller's image, in image
/// order, with its field path, unit and meaning: what a generated header comments each value
/// with. Returns the count, which is save_image(controller).count (0 if a section nests deeper
/// than Describer::kMaxDepth).
template <class C, class OnField>
std::uint32_t describe_image(const C& controller, OnField&& on_field) {
  C copy = controller;
  law_image_detail::Describer<std::remove_reference_t<OnField>> describer(on_field);
  copy.visit_configuration(describer);
  return describer.overflow() ? 0 : describer.count();
}

/// Why an image was not restored.
enum class ImageStatus : std::uint8_t {
  kOk,
  kCorrupted,        ///< the checksum does not match the values, or count > capacity
  kWrongLayout,      ///< made for another law, or by a build with other declarations
  kNotFinite,        ///< a value is NaN or Inf where a configured law has none
  kCapacityTooSmall  ///< the law needs more than kLawImageCapacity numbers (a build error)
};

/// The image of a configured controller (any type with visit_configuration() and a LawType
/// with kClassName: LawController<Law>). A copy is walked, so the controller is untouched.
template <class C>
[[nodiscard]] LawImage save_image(const C& controller) noexcept {
  LawImage image;
  C copy = controller;
  law_image_detail::Walker<true> walker(image, C::LawType::kClassName);
  copy.visit_configuration(walker);
  image.count = walker.count();
  image.layout = walker.layout();
  image.checksum = law_image_detail::checksum(image);
  return image;
}

/// Restores a configured controller from its image and resets it. On any other status than
/// kOk the controller is unchanged. Real-time safe, but meant for start-up.
template <class C>
[[nodiscard]] ImageStatus restore_image(C& controller, const LawImage& image) noexcept {
  if (image.count > kLawImageCapacity) return ImageStatus::kCorrupted;
  if (law_image_detail::checksum(image) != image.checksum) return ImageStatus::kCorrupted;
  for (std::uint32_t i = 0; i < image.count; ++i) {
    const double v = image.values[i];
    // NaN is an `auto` only before configure(): a configured law holds finite numbers.
    if (!(v == v) || v - v != 0.0) return ImageStatus::kNotFinite;
  }
  C restored = controller;
  law_image_detail::Walker<false> walker(image, C::LawType::kClassName);
  restored.visit_configuration(walker);
  if (walker.overflow()) return ImageStatus::kCapacityTooSmall;
  if (walker.layout() != image.layout || walker.count() != image.count) {
    return ImageStatus::kWrongLayout;
  }
  controller = restored;
  controller.reset();
  return ImageStatus::kOk;
}

}  // namespace seaforce
