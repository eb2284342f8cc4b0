#pragma once
/// The files that carry a controller configured on the host to a drive's firmware
/// (`seaforce export-firmware`, docs/embedded.md):
///   - seaforce_params.h (C99): `static const sf_image seaforce_exported_image`, the law's image
///     (law_image.hpp) with every number exact as a hex-float literal and commented with its
///     field path, unit and meaning, and the loop's defines (period, rate, kind, torque limit,
///     source), for sf_controller_init() of seaforce/c/seaforce_control.h;
///   - seaforce_law.hpp (C++20): the law's class as ExportedController and
///     make_exported_controller(), which restores the same image without configure();
///   - controller.yaml: the controller section that sf_image_from_yaml() (or a scenario file's
///     `controller:`) turns back into the same image on the desktop.
/// Everything is derived from the declarations: the registry row, the law's class name and its
/// visit_configuration(); nothing here knows a law.
///
///   AnyController c = make_controller(scenario.controller, scenario.sim.control_period());
///   FirmwareFiles files = export_firmware(c, {"configs/x.yaml", {"--controller ilar"}, 3000.0});
///   write(dir / kParamsHeaderName, files.params_header); ...

#include <string>
#include <string_view>
#include <vector>

#include "seaforce/control/any_controller.hpp"

namespace seaforce {

/// Where an exported controller came from, for the headers' comments and defines.
struct FirmwareSource {
  std::string config;                 ///< the scenario file; empty: the built-in defaults
  std::vector<std::string> settings;  ///< what the command line set after it, in order
  double loop_rate = 0.0;             ///< the rate the loop runs at [Hz] (sim.control_rate)
};

/// The text of each file, ready to be written.
struct FirmwareFiles {
  std::string params_header;    ///< kParamsHeaderName
  std::string law_header;       ///< kLawHeaderName
  std::string controller_yaml;  ///< kControllerYamlName
};

inline constexpr std::string_view kParamsHeaderName = "seaforce_params.h";
inline constexpr std::string_view kLawHeaderName = "seaforce_law.hpp";
inline constexpr std::string_view kControllerYamlName = "controller.yaml";

/// The files for a configured controller. Throws ConfigError when the loop rate is not
/// positive and finite, InvariantError when the image holds a number that is not finite (a
/// configured law has none).
[[nodiscard]] FirmwareFiles export_firmware(const AnyController& controller,
                                            const FirmwareSource& source);

/// The header of a law class, derived from its name as every law's header is named:
/// "IntegralSlidingModeController" -> "seaforce/control/integral_sliding_mode_controller.hpp".
[[nodiscard]] std::string law_class_header(std::string_view class_name);

/// A double as an exact C99 hexadecimal floating literal: "0x1.0a3d70a3d70a4p+0", "-0x1p-3",
/// "0x0p+0". strtod() reads it back to the same bits. The value must be finite.
[[nodiscard]] std::string hex_float_literal(double value);

}  // namespace seaforce
