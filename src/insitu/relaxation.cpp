// SPDX-License-Identifier: GPL-3.0-or-later
#include "insitu/relaxation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/interrupt.hpp"

namespace brisance::insitu {

double critical_speed(const FarFieldStress& stress, double y, double velocity_ratio, const material::ElasticMaterial& rock) {
  const auto [larger, smaller] = stress.principal_magnitudes(y);
  const double magnitude = smaller > 0.0 ? smaller : larger;
  return velocity_ratio * magnitude / (rock.density * rock.p_wave_speed());
}

double damping_rate(double damping_ratio, double largest_extent, const material::ElasticMaterial& rock) {
  const double lowest_frequency = std::numbers::pi * rock.s_wave_speed() / (2.0 * largest_extent);
  return 2.0 * damping_ratio * lowest_frequency;
}

void remove_rigid_part(std::span<const double> weight, std::span<const double> x, std::span<const double> y, double* vx,
                       double* vy, std::size_t stride) {
  double total = 0.0, mean_x = 0.0, mean_y = 0.0, centre_x = 0.0, centre_y = 0.0;
  for (std::size_t i = 0; i < weight.size(); ++i) {
    total += weight[i];
    mean_x += weight[i] * vx[i * stride], mean_y += weight[i] * vy[i * stride];
    centre_x += weight[i] * x[i], centre_y += weight[i] * y[i];
  }
  centre_x /= total, centre_y /= total;
  mean_x /= total, mean_y /= total;
  double moment = 0.0, inertia = 0.0;
  for (std::size_t i = 0; i < weight.size(); ++i) {
    const double rx = x[i] - centre_x, ry = y[i] - centre_y;
    moment += weight[i] * (rx * (vy[i * stride] - mean_y) - ry * (vx[i * stride] - mean_x));
    inertia += weight[i] * (rx * rx + ry * ry);
  }
  const double spin = moment / inertia;
  for (std::size_t i = 0; i < weight.size(); ++i) {
    vx[i * stride] -= mean_x - spin * (y[i] - centre_y);
    vy[i * stride] -= mean_y + spin * (x[i] - centre_x);
  }
}

void remove_rigid_motion(fdem::NodeArrays& nodes) {
  remove_rigid_part(nodes.mass, nodes.x, nodes.y, nodes.vx.data(), nodes.vy.data(), 1);
}

RelaxationResult relax(fdem::Solver& solver, const RelaxationSettings& settings) {
  RelaxationResult result;
  solver.begin_relaxation(settings.damping_rate, settings.scale_masses);
  result.time_step = solver.time_step();
  result.largest_mass_scale = solver.largest_mass_scale();
  double below_since = -1.0;  // time from which every check found the speeds below v_cr
  while (true) {
    const double time = solver.time();
    solver.set_static_force_scale(settings.ramp_time > 0.0 ? std::min(1.0, time / settings.ramp_time) : 1.0);
    solver.step();
    ++result.steps;
    if (result.steps % settings.check_interval != 0 && solver.time() < settings.max_time) continue;
    if (pending_interrupt()) {  // the run stops; its loop writes the state reached
      result.interrupted = true;
      break;
    }
    if (settings.remove_rigid_motion) remove_rigid_motion(solver.nodes());
    result.max_speed = solver.max_speed();
    if (settings.on_check) settings.on_check(solver.time(), result.steps, result.max_speed);
    if (solver.time() >= settings.ramp_time && result.max_speed < settings.critical_speed) {
      if (below_since < 0.0) below_since = solver.time();
      if (solver.time() - below_since >= settings.hold_time) {
        result.converged = true;
        break;
      }
    } else {
      below_since = -1.0;
    }
    if (solver.time() >= settings.max_time) break;
  }
  result.time = solver.time();
  solver.set_static_force_scale(1.0);
  solver.end_relaxation();
  return result;
}

}  // namespace brisance::insitu
