#pragma once
/// Owning handles for MuJoCo's model and data (the model/data split of mjModel and mjData), and
/// the MJCF loader that turns MuJoCo's compiler message into a ConfigError naming the field.
///
///   MjModelPtr model = load_mjcf(resolve_mjcf_path(sim.mujoco_model, "sim.mujoco_model"),
///                                "sim.mujoco_model");        // throws ConfigError
///   MjDataPtr data = make_data(*model);

#include <memory>
#include <string>

struct mjModel_;
struct mjData_;

namespace seaforce {

struct MjModelDeleter {
  void operator()(mjModel_* model) const noexcept;
};
struct MjDataDeleter {
  void operator()(mjData_* data) const noexcept;
};
using MjModelPtr = std::unique_ptr<mjModel_, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData_, MjDataDeleter>;

/// The model the MuJoCo engine loads when sim.mujoco_model is empty.
inline constexpr const char* kDefaultMujocoModel = "sea_wood.xml";

/// The directory of the shipped MJCF models: $SEAFORCE_MODELS_DIR when set, else the source
/// tree's models/ when it exists (a build tree), else the installed share/seaforce/models.
[[nodiscard]] std::string shipped_models_directory();

/// The file an MJCF path names: the path itself when it exists, else the same name under
/// shipped_models_directory(); empty means kDefaultMujocoModel. Throws ConfigError
/// "<field> = '<path>': no such file (also looked in <dir>)".
[[nodiscard]] std::string resolve_mjcf_path(const std::string& path, const std::string& field);

/// Parses and compiles an MJCF file. Throws ConfigError "<field> = '<path>': <MuJoCo's message>".
[[nodiscard]] MjModelPtr load_mjcf(const std::string& path, const std::string& field);

/// mj_makeData, checked (MuJoCo returns null when the arena cannot be allocated).
[[nodiscard]] MjDataPtr make_data(const mjModel_& model);

/// Replaces MuJoCo's default warning handler, which prints to stdout from inside mj_step, by one
/// that only counts; MuJoCo also counts each warning per mjData (mjData::warning). Idempotent;
/// leaves a handler installed by the application alone. Called by the engine's constructor.
void silence_mujoco_warnings() noexcept;

/// Warnings seen by the handler of silence_mujoco_warnings() in this process.
[[nodiscard]] long long mujoco_warning_count() noexcept;

}  // namespace seaforce
