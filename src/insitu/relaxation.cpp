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

void remove_rigid_motion(fdem::NodeArrays& nodes) {
  double mass = 0.0, momentum_x = 0.0, momentum_y = 0.0, centre_x = 0.0, centre_y = 0.0;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    mass += nodes.mass[i];
    momentum_x += nodes.mass[i] * nodes.vx[i], momentum_y += nodes.mass[i] * nodes.vy[i];
    centre_x += nodes.mass[i] * nodes.x[i], centre_y += nodes.mass[i] * nodes.y[i];
  }
  centre_x /= mass, centre_y /= mass;
  const double velocity_x = momentum_x / mass, velocity_y = momentum_y / mass;
  double angular_momentum = 0.0, inertia = 0.0;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const double rx = nodes.x[i] - centre_x, ry = nodes.y[i] - centre_y;
    angular_momentum += nodes.mass[i] * (rx * (nodes.vy[i] - velocity_y) - ry * (nodes.vx[i] - velocity_x));
    inertia += nodes.mass[i] * (rx * rx + ry * ry);
  }
  const double spin = angular_momentum / inertia;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    nodes.vx[i] -= velocity_x - spin * (nodes.y[i] - centre_y);
    nodes.vy[i] -= velocity_y + spin * (nodes.x[i] - centre_x);
  }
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
