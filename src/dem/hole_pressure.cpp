// SPDX-License-Identifier: GPL-3.0-or-later
#include "dem/hole_pressure.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/error.hpp"

namespace brisance::dem {

HoleLining hole_lining(const Packing& packing, std::size_t hole) {
  if (hole >= packing.parameters.holes.size())
    throw InputError("dem: the packing has " + std::to_string(packing.parameters.holes.size()) + " holes, not hole " +
                     std::to_string(hole + 1));
  const PackingHole& spec = packing.parameters.holes[hole];
  HoleLining lining;
  lining.centre_x = spec.x;
  lining.centre_y = spec.y;
  lining.radius = 0.5 * spec.diameter;
  std::vector<ParticleIndex> disks = packing.touching(hole_boundary(packing.parameters.shape, hole));
  if (disks.empty()) throw InputError("dem: no disk lines hole " + std::to_string(hole + 1));
  const ParticleSet& particles = packing.particles;
  auto angle = [&](ParticleIndex i) { return std::atan2(particles.y[i] - spec.y, particles.x[i] - spec.x); };
  std::sort(disks.begin(), disks.end(), [&](ParticleIndex a, ParticleIndex b) { return angle(a) < angle(b); });
  const std::size_t count = disks.size();
  lining.particles = disks;
  lining.share.resize(count);
  for (const ParticleIndex i : disks)
    lining.initial_distance.push_back(std::hypot(particles.x[i] - spec.x, particles.y[i] - spec.y));
  for (std::size_t k = 0; k < count; ++k) {
    double before = angle(disks[(k + count - 1) % count]), after = angle(disks[(k + 1) % count]);
    const double here = angle(disks[k]);
    if (before >= here) before -= 2.0 * std::numbers::pi;  // wrap around the cut at +-pi
    if (after <= here) after += 2.0 * std::numbers::pi;
    lining.share[k] = count == 1 ? 2.0 * std::numbers::pi * lining.radius : 0.5 * lining.radius * (after - before);
  }
  return lining;
}

double current_hole_radius(const HoleLining& lining, const ParticleSet& particles) {
  double weighted = 0.0, total = 0.0;
  for (std::size_t k = 0; k < lining.particles.size(); ++k) {
    const ParticleIndex i = lining.particles[k];
    const double distance = std::hypot(particles.x[i] - lining.centre_x, particles.y[i] - lining.centre_y);
    weighted += lining.share[k] * (distance - lining.initial_distance[k]);
    total += lining.share[k];
  }
  return lining.radius + (total > 0.0 ? weighted / total : 0.0);
}

double adiabatic_factor(const HoleLining& lining, const ParticleSet& particles, double gamma) {
  const double widened = current_hole_radius(lining, particles);
  if (!(widened > lining.radius)) return 1.0;  // products only expand: no recompression
  return std::pow(lining.radius / widened, 2.0 * gamma);
}

void apply_hole_pressure(const HoleLining& lining, ParticleSet& particles, double pressure) {
  for (std::size_t k = 0; k < lining.particles.size(); ++k) {
    const ParticleIndex i = lining.particles[k];
    const double dx = particles.x[i] - lining.centre_x, dy = particles.y[i] - lining.centre_y;
    const double distance = std::hypot(dx, dy);
    if (!(distance > 0.0)) continue;
    const double force = pressure * lining.share[k] * model_thickness;
    particles.force_x[i] += force * dx / distance;
    particles.force_y[i] += force * dy / distance;
  }
}

}  // namespace brisance::dem
