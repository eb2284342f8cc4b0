#include "seaforce/embedded/firmware_export.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "seaforce/config/controller_yaml.hpp"
#include "seaforce/control/law_image.hpp"
#include "seaforce/core/config_error.hpp"

namespace seaforce {
namespace {

constexpr double kDt = 1.0 / 5000.0;

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

/// The numbers of the initializer's `.values = {` block, read back with strtod as a C
/// compiler reads the literals.
std::vector<double> header_values(const std::string& header) {
  std::vector<double> values;
  std::size_t at = header.find(".values = {\n");
  EXPECT_NE(at, std::string::npos);
  at = header.find('\n', at) + 1;
  while (header.compare(at, 4, "    ") == 0) {
    char* end = nullptr;
    values.push_back(std::strtod(header.c_str() + at + 4, &end));
    EXPECT_EQ(*end, ',');
    at = header.find('\n', at) + 1;
  }
  return values;
}

/// Each kind's preset with a nominal model that is not the default one, so that a field the
/// export leaves out shows up.
AnyController configured(ControllerKind kind) {
  ControllerConfig config(kind);
  config.nominal().spring_stiffness = 1.3;
  config.nominal().motor_inertia *= 1.1;
  config.torque_limit() = 1.7;
  return make_controller(config, kDt);
}

ControllerInput input(int n) {
  ControllerInput in;
  in.tau_d = 0.5 * std::sin(0.01 * n);
  in.tau_d_dot = 5.0 * std::cos(0.01 * n);
  in.theta_h = 0.1 * std::sin(0.003 * n);
  in.theta_m = in.theta_h + 0.4 * std::sin(0.01 * n - 0.2);
  in.omega_m = std::cos(0.05 * n);
  in.alpha_h = 20.0 * std::sin(0.07 * n);
  return in;
}

TEST(FirmwareExport, TheParamsHeaderHoldsTheImageExactlyForEveryKind) {
  for (const ControllerRow& row : kControllerRegistry) {
    SCOPED_TRACE(std::string(row.name));
    AnyController host = configured(row.kind);
    const LawImage image = host.image();
    const FirmwareFiles files = export_firmware(host, {"x.yaml", {"--controller a"}, 5000.0});
    const std::vector<double> values = header_values(files.params_header);
    ASSERT_EQ(values.size(), image.count);
    LawImage read = image;
    for (std::size_t i = 0; i < values.size(); ++i) {
      ASSERT_TRUE(same_bits(values[i], image.values[i])) << i << ": " << values[i];
      read.values[i] = values[i];
    }
    EXPECT_NE(files.params_header.find("#define SEAFORCE_CONTROLLER_KIND \"" +
                                       std::string(row.name) + "\""),
              std::string::npos);
    EXPECT_NE(files.params_header.find("#define SEAFORCE_LOOP_RATE_HZ 0x1.388p+12"),
              std::string::npos);
    EXPECT_NE(files.params_header.find("#define SEAFORCE_TORQUE_LIMIT_NM 0x1.b333333333333p+0"),
              std::string::npos);
    EXPECT_NE(files.params_header.find("do not edit"), std::string::npos);
    // The values read back restore a controller bit for bit the host's.
    visit_law(host.law(), [&](const auto& law) {
      using C = std::decay_t<decltype(law)>;
      C target{kUnconfigured};
      ASSERT_EQ(restore_image(target, read), ImageStatus::kOk);
      for (int n = 0; n < 400; ++n) {
        ASSERT_TRUE(same_bits(host.update(input(n)).tau_m, target.update(input(n)).tau_m)) << n;
      }
    });
  }
}

TEST(FirmwareExport, EachValueIsCommentedWithItsFieldPathUnitAndMeaning) {
  const AnyController ilar = configured(ControllerKind::kIlar);
  const std::string header = export_firmware(ilar, {"", {}, 5000.0}).params_header;
  EXPECT_NE(header.find("/* [1] parameters.nominal.spring_stiffness [Nm/rad] = 1.3: "),
            std::string::npos)
      << header;
  EXPECT_NE(header.find(" parameters.resonator."), std::string::npos);
  EXPECT_NE(header.find(" dt [s] = 2e-04: control period */"), std::string::npos);
  EXPECT_NE(header.find("#define SEAFORCE_SOURCE_CONFIG \"\""), std::string::npos);
}

TEST(FirmwareExport, TheLawHeaderNamesTheClassAndItsHeaderExists) {
  for (const ControllerRow& row : kControllerRegistry) {
    const AnyController host = configured(row.kind);
    const std::string law = export_firmware(host, {"", {}, 5000.0}).law_header;
    visit_law(host.law(), [&](const auto& c) {
      const std::string name = std::decay_t<decltype(c)>::LawType::kClassName;
      EXPECT_NE(law.find("using ExportedController = seaforce::" + name + ";"), std::string::npos);
      const std::string header = law_class_header(name);
      EXPECT_NE(law.find("#include \"" + header + "\""), std::string::npos);
      EXPECT_TRUE(
          std::filesystem::exists(std::filesystem::path(SEAFORCE_SOURCE_DIR) / "include" / header))
          << header;
    });
  }
}

TEST(FirmwareExport, ControllerYamlGivesTheSameImageBack) {
  for (const ControllerRow& row : kControllerRegistry) {
    SCOPED_TRACE(std::string(row.name));
    const AnyController host = configured(row.kind);
    const std::string yaml = export_firmware(host, {"", {}, 5000.0}).controller_yaml;
    const LawImage again =
        make_controller(load_controller_yaml(yaml, "controller.yaml"), kDt).image();
    const LawImage image = host.image();
    EXPECT_EQ(again.layout, image.layout);
    EXPECT_EQ(again.checksum, image.checksum) << yaml;
  }
}

TEST(FirmwareExport, HexFloatLiteralsReadBackExactly) {
  for (const double x : {0.0, -0.0, 1.0, -0.125, 1.0 / 3000.0, 1.04, DBL_MAX, DBL_MIN, DBL_TRUE_MIN,
                         -1e-300, 2.0e15 + 1.0}) {
    const std::string literal = hex_float_literal(x);
    EXPECT_EQ(literal.find(std::signbit(x) ? "-0x" : "0x"), 0u) << literal;
    EXPECT_TRUE(same_bits(std::strtod(literal.c_str(), nullptr), x)) << literal;
  }
  EXPECT_EQ(hex_float_literal(2.0), "0x1p+1");
}

TEST(FirmwareExport, ALoopRateThatIsNotPositiveIsRefusedNamingIt) {
  const AnyController host = configured(ControllerKind::kIla);
  try {
    (void)export_firmware(host, {"", {}, 0.0});
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("loop_rate = 0"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace seaforce
