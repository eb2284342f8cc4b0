#include "seaforce/mujoco/mujoco_model.hpp"

#include <mujoco/mujoco.h>

#include <array>
#include <atomic>
#include <cstdlib>
#include <filesystem>

#include "seaforce/core/config_error.hpp"

namespace seaforce {

void MjModelDeleter::operator()(mjModel* model) const noexcept { mj_deleteModel(model); }
void MjDataDeleter::operator()(mjData* data) const noexcept { mj_deleteData(data); }

std::string shipped_models_directory() {
  if (const char* env = std::getenv("SEAFORCE_MODELS_DIR"); env != nullptr && *env != '\0') {
    return env;
  }
  std::error_code error;
  if (std::filesystem::is_directory(SEAFORCE_SOURCE_MODELS_DIR, error)) {
    return SEAFORCE_SOURCE_MODELS_DIR;
  }
  return SEAFORCE_INSTALL_MODELS_DIR;
}

std::string resolve_mjcf_path(const std::string& path, const std::string& field) {
  const std::string name = path.empty() ? std::string(kDefaultMujocoModel) : path;
  std::error_code error;
  if (!path.empty() && std::filesystem::is_regular_file(name, error)) return name;
  const std::filesystem::path shipped = std::filesystem::path(shipped_models_directory()) / name;
  if (std::filesystem::is_regular_file(shipped, error)) return shipped.string();
  throw ConfigError(field + " = '" + name + "': no such file (also looked in " +
                    shipped_models_directory() + ")");
}

MjModelPtr load_mjcf(const std::string& path, const std::string& field) {
  std::array<char, 1024> message{};
  MjModelPtr model(
      mj_loadXML(path.c_str(), nullptr, message.data(), static_cast<int>(message.size())));
  if (!model) {
    throw ConfigError(field + " = '" + path + "': MuJoCo cannot load it: " + message.data());
  }
  return model;
}

MjDataPtr make_data(const mjModel& model) {
  MjDataPtr data(mj_makeData(&model));
  if (!data) throw ConfigError("sim.mujoco_model: MuJoCo cannot allocate mjData for the model");
  return data;
}

namespace {
std::atomic<long long> warnings{0};
void count_warning(const char*) { warnings.fetch_add(1, std::memory_order_relaxed); }
}  // namespace

void silence_mujoco_warnings() noexcept {
  if (mju_user_warning == nullptr) mju_user_warning = &count_warning;
}

long long mujoco_warning_count() noexcept { return warnings.load(std::memory_order_relaxed); }

}  // namespace seaforce
