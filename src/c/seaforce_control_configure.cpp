// The C ABI's desktop half (seaforce_control.h): a controller's image from the YAML of a
// scenario's `controller:` section, read by the scenario loader itself, so that a bad field
// gets the message `seaforce simulate` gives. Nothing thrown here crosses into C: every
// exception becomes a status and the message in the caller's buffer.

#include <cstring>
#include <exception>
#include <new>
#include <string>
#include <string_view>

#include "seaforce/c/image_of.hpp"
#include "seaforce/c/seaforce_control.h"
#include "seaforce/config/controller_yaml.hpp"
#include "seaforce/control/any_controller.hpp"
#include "seaforce/control/law_controller.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/validation.hpp"

namespace seaforce {
namespace {

/// Where messages say the YAML came from: the argument's name.
constexpr std::string_view kYamlSource = "controller_yaml";

/// Copies message into the caller's buffer, cut to its size, always NUL-terminated.
void write_message(char* error, std::size_t error_size, std::string_view message) noexcept {
  if (error == nullptr || error_size == 0) return;
  const std::size_t n = message.size() < error_size - 1 ? message.size() : error_size - 1;
  std::memcpy(error, message.data(), n);
  error[n] = '\0';
}

/// Throws ConfigError naming the field, or anything the loader throws.
sf_image image_from_yaml(const char* controller_yaml, double control_period) {
  Validator("")
      .positive("control_period", control_period, kMaxControlPeriod, "s")
      .throw_if_invalid();
  const ControllerConfig config = load_controller_yaml(controller_yaml, kYamlSource);
  try {
    return image_of(make_controller(config, control_period));
  } catch (const ConfigError& e) {
    // Configuring at this period found what the section alone could not (the loader checked
    // it at the default rate): say where the section came from, as the loader does.
    throw ConfigError(std::string(kYamlSource) + ": " + e.what());
  }
}

}  // namespace
}  // namespace seaforce

using namespace seaforce;

extern "C" {

sf_status sf_image_from_yaml(const char* controller_yaml, double control_period, sf_image* image,
                             char* error, size_t error_size) {
  write_message(error, error_size, "");
  if (controller_yaml == nullptr || image == nullptr) {
    write_message(error, error_size,
                  controller_yaml == nullptr ? "controller_yaml is NULL" : "image is NULL");
    return SF_ERROR_NULL_ARGUMENT;
  }
  try {
    *image = image_from_yaml(controller_yaml, control_period);
    return SF_OK;
  } catch (const std::bad_alloc&) {
    write_message(error, error_size, "out of memory while reading controller_yaml");
  } catch (const std::exception& e) {
    write_message(error, error_size, e.what());
  } catch (...) {
    write_message(error, error_size, "unknown error while reading controller_yaml");
  }
  return SF_ERROR_INVALID_CONFIG;
}

sf_status sf_controller_configure(sf_controller* controller, const char* controller_yaml,
                                  double control_period, char* error, size_t error_size) {
  if (controller == nullptr) {
    write_message(error, error_size, "controller is NULL");
    return SF_ERROR_NULL_ARGUMENT;
  }
  // Zeroed storage holds no controller (seaforce_control.cpp): an error leaves one that
  // commands zero torque.
  std::memset(controller->storage.bytes, 0, sizeof controller->storage.bytes);
  sf_image image;
  const sf_status status =
      sf_image_from_yaml(controller_yaml, control_period, &image, error, error_size);
  if (status != SF_OK) return status;
  const sf_status restored = sf_controller_init(controller, &image);
  if (restored != SF_OK) {
    write_message(error, error_size,
                  "the controller's own image was refused by sf_controller_init(): a defect of "
                  "this build");
  }
  return restored;
}

}  // extern "C"
