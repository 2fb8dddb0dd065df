// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Models shared by the fdem unit tests.
#include <cmath>

#include "fdem/model_setup.hpp"
#include "mesh/mesh_generator.hpp"

namespace brisance::fdem::testing {

/// A 0.5 m disc with a 100 mm hole (about 5,000 triangles), seed 001's rock, joints with varying
/// strengths, damping and contact, loaded by the seed 001 pulse; the gas follows into the cracks
/// from 5 µs. With `rankine`, the cracks form in the triangles by seed 000's Rankine softening
/// (f_t 6 MPa, G_f 200 J/m²) instead of in the joints.
inline ModelSetup blast_disc(bool rankine = false) {
  ModelSetup setup;
  setup.mesh = mesh::generate_mesh({mesh::DomainShape::Kind::disc, 0.0, 0.0, 0.5}, {{"hole", 0.0, 0.0, 0.1}}, {0.004, 0.01});
  setup.rock = {2825.0, 18e9, 0.17, material::PlaneAssumption::strain};
  setup.boundaries = {{"outer", core::BoundaryKind::non_reflecting}};
  setup.loads.push_back({"hole", explosive::ExponentialPulse{1981.7e6, 25e-6}, 0.0, false});
  fracture::FractureParameters fracture;
  fracture.strength = {6e6, 19e6, std::tan(40.0 * M_PI / 180.0)};
  fracture.constants = {540e9,
                        540e9,
                        200.0,
                        600.0,
                        fracture::SofteningCurve::munjiza,
                        fracture::softening_integral(fracture::SofteningCurve::munjiza)};
  fracture.strength_variation = 0.2;
  if (rankine) {
    fracture.model = fracture::FractureModel::rankine;
    fracture.rankine = {6e6, 200.0, fracture::CharacteristicLength::projected, {}};
  }
  setup.fracture = fracture;
  setup.damping_ratio = 1.0;
  setup.contact = contact::ContactParameters{78.2e9, 40.0 * M_PI / 180.0, 0.0};
  setup.gas =
      GasSetup{{GasHole{"hole", gas::HoleCharge{180.2e6, 5e-6, false}, 0.0}}, gas::ConstantFrontParameters{}, std::nullopt};
  return setup;
}

}  // namespace brisance::fdem::testing
