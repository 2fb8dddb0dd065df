// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Shared set-ups of the packing and lab-test unit tests: the reduced seed 004 specimens.
#include "dem/packing.hpp"
#include "dem_test_support.hpp"

namespace brisance::dem::testing {

/// A rectangular packing domain, width x height [m].
inline PackingShape rectangle(double width, double height) {
  PackingShape shape;
  shape.kind = PackingShape::Kind::rectangle;
  shape.width = width;
  shape.height = height;
  return shape;
}

/// Seed 004 disks halved: R uniform in [0.25, 0.5] mm (the seed's 0.5-1 mm at the same ratio 2,
/// so that a 20 mm wide sample is ~27 disks across, as the seed's 54 mm one with 0.5-1 mm disks
/// is ~36), E_c of Table 3, seed 4.
inline PackingParameters seed004_packing(PackingShape shape) {
  PackingParameters parameters;
  parameters.shape = shape;
  parameters.radius_min = 0.25e-3;
  parameters.radius_max = 0.5e-3;
  parameters.density = rock_density;
  parameters.contact_modulus = table3_parameters().contact.youngs_modulus;
  parameters.seed = 4;
  return parameters;
}

/// The reduced UCS specimen, 20 mm x 40 mm (the seed's is 54 x 110 mm).
inline PackingParameters reduced_ucs_specimen() { return seed004_packing(rectangle(0.02, 0.04)); }

/// The reduced Brazilian disc, 20 mm across (the seed's is 54 mm).
inline PackingParameters reduced_brazilian_disc() {
  PackingShape shape;
  shape.kind = PackingShape::Kind::disc;
  shape.diameter = 0.02;
  return seed004_packing(shape);
}

}  // namespace brisance::dem::testing
