// Configures ILAR from the installed headers and library and checks one update against the
// law: with tau_s = tau_d and no motion, the command is the feed-forward tau_d.
#include <cmath>
#include <cstdio>
#include <seaforce/control/integral_sliding_mode_controller.hpp>

int main() {
  seaforce::IntegralSlidingModeController ilar;
  seaforce::IntegralSlidingModeController::Parameters p;
  p.boundary = seaforce::BoundaryKind::kLinearResonator;
  ilar.configure(p, 1.0 / 3000.0);
  const double k = p.nominal.spring_stiffness;
  seaforce::ControllerInput in;
  in.tau_d = 0.1;
  in.theta_m = 0.1 / k;  // tau_s = k (theta_m - theta_h) = tau_d
  const seaforce::ControllerOutput out = ilar.update(in);
  std::printf("tau_m = %.6f Nm\n", out.tau_m);
  return std::abs(out.tau_m - in.tau_d) < 1e-9 ? 0 : 1;
}
