#include "seaforce/control/law_image.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <variant>
#include <vector>

#include "seaforce/control/controller_registry.hpp"

namespace seaforce {
namespace {

/// Moves every number of a parameter struct away from its default (5 % where the range allows),
/// so that a field the image forgot shows up as a different output.
struct Perturb {
  template <class T>
  void field(std::string_view, T& value, const FieldSpec& spec) {
    if constexpr (std::is_same_v<T, double>) {
      if (std::isfinite(value) && value != 0.0 && spec.range.contains(value * 1.05)) {
        value *= 1.05;
      }
    }
  }
  template <class T>
  void section(std::string_view, T& object) {
    object.visit(*this);
  }
};

ControllerInput random_input(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> noise(-1.0, 1.0);
  const double t = n / 3000.0;
  ControllerInput in;
  in.tau_d = 0.8 * std::sin(2.0 * 3.14159 * 4.0 * t);
  in.tau_d_dot = 20.0 * std::cos(2.0 * 3.14159 * 4.0 * t);
  in.tau_d_ddot = 500.0 * noise(rng);
  in.theta_h = 0.2 * noise(rng);
  in.theta_m = in.theta_h + 0.002 * noise(rng);
  in.omega_m = 3.0 * noise(rng);
  in.omega_h = 3.0 * noise(rng);
  in.alpha_h = 50.0 * noise(rng);
  return in;
}

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

/// Runs the test body for the controller class of each registry row, with its preset.
template <class Body>
void for_each_kind(Body body) {
  for (const ControllerRow& row : kControllerRegistry) {
    std::visit(
        [&](const auto& preset) {
          using Parameters = std::decay_t<decltype(preset)>;
          [&]<std::size_t... I>(std::index_sequence<I...>) {
            (
                [&] {
                  using C = std::variant_alternative_t<I, ControllerLaws::Variant>;
                  if constexpr (std::is_same_v<typename C::Parameters, Parameters>) {
                    body.template operator()<C>(std::string(row.name), preset);
                  }
                }(),
                ...);
          }
          (std::make_index_sequence<ControllerLaws::size>{});
        },
        row.preset());
  }
}

TEST(LawImage, ARestoredControllerIsBitForBitTheConfiguredOneForEveryKind) {
  for_each_kind([]<class C>(const std::string& kind, typename C::Parameters p) {
    SCOPED_TRACE(kind);
    Perturb perturb;
    p.visit(perturb);
    const C host(p, 1.0 / 5000.0);
    const LawImage image = save_image(host);
    ASSERT_LE(image.count, kLawImageCapacity);

    // The target starts from a controller configured otherwise (the defaults at 3 kHz): every
    // number the image leaves out would keep that configuration's value.
    C source = host;
    C target;
    ASSERT_EQ(restore_image(target, image), ImageStatus::kOk);
    std::mt19937_64 rng(7);
    for (int n = 0; n < 3000; ++n) {
      const ControllerInput in = random_input(rng, n);
      const ControllerOutput a = source.update(in);
      const ControllerOutput b = target.update(in);
      ASSERT_TRUE(same_bits(a.tau_m, b.tau_m))
          << "sample " << n << ": " << a.tau_m << " vs " << b.tau_m;
      ASSERT_TRUE(same_bits(a.w, b.w)) << "sample " << n;
      ASSERT_TRUE(same_bits(a.tau_r, b.tau_r)) << "sample " << n;
      ASSERT_EQ(a.status.flags, b.status.flags) << "sample " << n;
    }
    EXPECT_EQ(target.dt(), host.dt());
  });
}

TEST(LawImage, ARestoredUnconfiguredControllerMatchesTheHostOne) {
  for_each_kind([]<class C>(const std::string& kind, typename C::Parameters p) {
    SCOPED_TRACE(kind);
    C host(p, 1.0 / 3000.0);
    C target{kUnconfigured};
    ASSERT_EQ(restore_image(target, save_image(host)), ImageStatus::kOk);
    std::mt19937_64 rng(11);
    for (int n = 0; n < 500; ++n) {
      const ControllerInput in = random_input(rng, n);
      ASSERT_TRUE(same_bits(host.update(in).tau_m, target.update(in).tau_m)) << n;
    }
  });
}

TEST(LawImage, AnImageOfAnotherKindIsRefusedAndChangesNothing) {
  // ISM and ILA share a class but not a layout: ILA declares the boundary layer.
  IntegralSlidingModeController::Parameters ila;
  ila.boundary = BoundaryKind::kLinear;
  const LawImage ila_image = save_image(IntegralSlidingModeController(ila, 1.0 / 3000.0));
  IntegralSlidingModeController ism;
  const double before = ism.parameters().switching_gain;
  EXPECT_EQ(restore_image(ism, save_image(SuperTwistingController())), ImageStatus::kWrongLayout);
  // The ILA image is a valid ISM-class image: it turns the controller into ILA.
  EXPECT_EQ(restore_image(ism, ila_image), ImageStatus::kOk);
  EXPECT_EQ(ism.parameters().boundary, BoundaryKind::kLinear);
  EXPECT_EQ(ism.parameters().switching_gain, before);
}

TEST(LawImage, ACorruptedImageIsRefused) {
  const IntegralSlidingModeController host;
  LawImage image = save_image(host);
  image.values[3] = std::nextafter(image.values[3], 1e300);
  IntegralSlidingModeController target;
  EXPECT_EQ(restore_image(target, image), ImageStatus::kCorrupted);
  image = save_image(host);
  image.count = kLawImageCapacity + 1;
  EXPECT_EQ(restore_image(target, image), ImageStatus::kCorrupted);
  image = save_image(host);
  image.values[0] = std::nan("");
  image.checksum = law_image_detail::checksum(image);
  EXPECT_EQ(restore_image(target, image), ImageStatus::kNotFinite);
}

TEST(LawImage, DescribeImageNamesEveryNumberOfTheImageInItsOrder) {
  for_each_kind([]<class C>(const std::string& kind, typename C::Parameters p) {
    SCOPED_TRACE(kind);
    const C host(p, 1.0 / 3000.0);
    const LawImage image = save_image(host);
    std::vector<std::string> paths;
    const std::uint32_t count = describe_image(host, [&](const ImageField& field) {
      ASSERT_EQ(field.index, paths.size());
      ASSERT_LT(field.index, image.count);
      EXPECT_TRUE(same_bits(field.value, image.values[field.index])) << field.index;
      std::string path;
      for (const std::string_view part : field.path) path += std::string(part) + ".";
      paths.push_back(path);
    });
    EXPECT_EQ(count, image.count);
    ASSERT_EQ(paths.size(), image.count);
    // Every number has its own path, under the controller's three sections.
    std::vector<std::string> sorted = paths;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end());
    EXPECT_EQ(paths.front().rfind("parameters.", 0), 0u) << paths.front();
    EXPECT_NE(std::find(paths.begin(), paths.end(), "dt."), paths.end());
  });
}

TEST(LawImage, DescribeImageGivesUnitsAndMeanings) {
  IntegralSlidingModeController::Parameters p;
  p.boundary = BoundaryKind::kLinearResonator;
  const IntegralSlidingModeController ilar(p, 1.0 / 3000.0);
  bool saw_stiffness = false;
  bool saw_boundary = false;
  (void)describe_image(ilar, [&](const ImageField& field) {
    const std::string_view name = field.path.back();
    if (field.path.size() == 3 && field.path[1] == "nominal" && name == "spring_stiffness") {
      saw_stiffness = true;
      EXPECT_EQ(field.spec->unit, "Nm/rad");
      EXPECT_FALSE(field.spec->doc.empty());
    }
    if (name == "boundary") {
      saw_boundary = true;
      EXPECT_EQ(field.value, static_cast<double>(BoundaryKind::kLinearResonator));
      EXPECT_NE(field.spec->doc.find("LINEAR_RESONATOR"), std::string_view::npos);
    }
  });
  EXPECT_TRUE(saw_stiffness);
  EXPECT_TRUE(saw_boundary);
}

TEST(LawImage, RestoreResetsTheState) {
  IntegralSlidingModeController host;
  ControllerInput in;
  in.tau_d = 0.5;
  (void)host.update(in);
  ASSERT_TRUE(host.state().surface.initialized);
  IntegralSlidingModeController target;
  (void)target.update(in);
  ASSERT_EQ(restore_image(target, save_image(host)), ImageStatus::kOk);
  EXPECT_FALSE(target.state().surface.initialized);
}

}  // namespace
}  // namespace seaforce
