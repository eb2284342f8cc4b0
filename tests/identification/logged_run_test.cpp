// A log is read from the columns `seaforce run` or `seaforce simulate` write, and a log that
// cannot be replayed is refused with the row and the column.

#include "seaforce/identification/logged_run.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace seaforce {
namespace {

std::filesystem::path write_log(const std::string& name, const std::string& text) {
  const auto file = std::filesystem::temp_directory_path() / ("seaforce_logged_run_" + name);
  std::ofstream(file) << text;
  return file;
}

std::string error_of(const std::filesystem::path& file) {
  try {
    (void)read_logged_run_csv(file);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(LoggedRun, ReadsTheColumnsOfSeaforceRun) {
  const auto file = write_log("run.csv",
                              "cycle,time,tau_d,tau_s,theta_m,theta_h,tau_command,w\n"
                              "0,0,0.1,0,0.5,0.25,1.5,nan\n"
                              "1,0.001,0.2,0,0.75,0.125,-2,nan\n");
  const LoggedRun log = read_logged_run_csv(file);
  ASSERT_EQ(log.size(), 2u);
  EXPECT_EQ(log.t[1], 0.001);
  EXPECT_EQ(log.tau_m[0], 1.5);
  EXPECT_EQ(log.tau_m[1], -2.0);
  EXPECT_EQ(log.theta_m[1], 0.75);
  EXPECT_EQ(log.theta_h[1], 0.125);
  EXPECT_EQ(log.tau_d[1], 0.2);
}

TEST(LoggedRun, ReadsTheColumnsOfSeaforceSimulateAfterItsComments) {
  const auto file = write_log("simulate.csv",
                              "# seaforce trace, format 1\n# units: s,Nm\n"
                              "t,tau_d,tau_s,tau_m,theta_m,theta_h\n"
                              "0,0,0,0.5,0,0\n0.5,0,0,0.25,1,2\n");
  const LoggedRun log = read_logged_run_csv(file);
  ASSERT_EQ(log.size(), 2u);
  EXPECT_EQ(log.tau_m[1], 0.25);
  EXPECT_EQ(log.theta_h[1], 2.0);
}

TEST(LoggedRun, RefusesAMissingColumnAndAFailedSample) {
  const std::string missing = error_of(write_log("missing.csv", "t,tau_m,theta_m\n0,0,0\n1,0,0\n"));
  EXPECT_NE(missing.find("no column 'theta_h'"), std::string::npos) << missing;
  const std::string failed =
      error_of(write_log("nan.csv", "t,tau_m,theta_m,theta_h\n0,0,0,0\n1,nan,0,0\n2,0,0,0\n"));
  EXPECT_NE(failed.find("row 2, column 'tau_m' is not finite"), std::string::npos) << failed;
  const std::string text =
      error_of(write_log("text.csv", "t,tau_m,theta_m,theta_h\n0,0,0,0\n1,x,0,0\n"));
  EXPECT_NE(text.find("'x' is not a number"), std::string::npos) << text;
}

}  // namespace
}  // namespace seaforce
