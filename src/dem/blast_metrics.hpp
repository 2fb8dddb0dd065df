// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Blast metrics of a bonded-particle run (seed 004, section 4-1: "a larger burden gives more
/// back-break and larger pieces, a smaller burden more crushing and powder"), measured on the
/// disks at their t = 0 positions, where the rock came from, so that thrown fragments count where
/// they were cut out.
///
/// Back-break. The broken bonds' contact points are binned on a grid of square cells of side
/// h = 2 R_max (one disk diameter: consecutive broken bonds along a crack fall in the same or a
/// neighbouring cell). The crack zone is flood-filled from the cells that meet a charged hole
/// grown by one cell (radius r + h) through the cracked cells, 8-connected; back_break is the
/// largest distance behind the hole row, -s = -(c - p0) . normal, of a broken bond in that zone
/// (0 if none lies behind the row). Cracks not linked to a hole by cracked cells, such as those at
/// a wall or a boundary, do not count.
///
/// Fragment size. A fragment of disks i has the solid area sum pi R_i^2; the rock it stands for
/// has the area A = sum pi R_i^2 / (1 - n), n the packing's porosity (the voids between the disks
/// are part of the rock), and the size d = sqrt(4 A / pi), the diameter of the disc of that area.
/// Disks that the packing left without any bond (floaters) are fragments from t = 0, not broken
/// rock: they are left out of every figure below.
///
/// Powder. powdered_area = sum of A over the fragments, anywhere in the model, with d below
/// powder_size (default 3 mean disk diameters: up to a disk with its ring of six neighbours,
/// sqrt(7/(1 - n)) = 2.9 diameters at n = 0.16, a fragment has no disk inside it, so it is rock
/// crushed below what the model resolves).
///
/// Blasted zone. The disks whose centres lie in front of the back-break line (s >= -back_break,
/// up to the free face), and along the row within the end holes' centres extended by S/2 (by B
/// for a single hole, the crater's half-width for a 90 degree breakout angle). An unbroken
/// burden is then one fragment joined to the rock behind, and counts as oversize; the in-situ
/// rock beyond the deepest connected crack is left out.
///
/// Oversize and passing curve. oversize_fraction = mass of the zone's disks in fragments with d
/// above oversize_size / mass of the zone's disks (default B/2: a piece half the burden across
/// means the burden broke into at most two across its depth; it scales with the model, from lab
/// blocks to benches; fix it when comparing burdens). The passing curve P(d) = mass of the zone's
/// disks in fragments of size <= d / zone mass, a step at each fragment size; a fragment that
/// straddles the zone's edge counts with its disks inside the zone only, at its whole size.
#include <optional>
#include <string>
#include <vector>

#include "dem/blast_geometry.hpp"
#include "dem/bond_set.hpp"
#include "dem/fragments.hpp"
#include "dem/particle_set.hpp"

namespace brisance::dem {

/// Thresholds and grid of the metrics; a value <= 0 takes its default (see the file comment).
struct BlastMetricsOptions {
  double powder_size = 0.0;    ///< [m]; default 3 mean disk diameters
  double oversize_size = 0.0;  ///< [m]; default B/2
  double cell_size = 0.0;      ///< [m]; default 2 R_max
};

/// Multiple of the mean disk diameter below which a fragment is powder by default [-].
inline constexpr double powder_diameters = 3.0;
/// Fraction of the burden above which a fragment is oversize by default [-].
inline constexpr double oversize_burden_fraction = 0.5;

/// One point of the passing curve: the fraction of the zone's mass in fragments of size <= size.
struct PassingPoint {
  double size = 0.0;     ///< d [m]
  double passing = 0.0;  ///< P(d) in [0, 1]
};

/// The metrics; an optional is empty when the blast geometry is undefined (`problem` says why).
struct BlastMetrics {
  double cell_size = 0.0;               ///< h of the crack grid [m]
  std::int64_t connected_cracks = 0;    ///< broken bonds in the crack zone linked to a hole
  std::int64_t broken_bonds = 0;        ///< all broken bonds
  std::optional<double> back_break;     ///< [m]
  double powder_size = 0.0;             ///< threshold used [m]
  double powdered_area = 0.0;           ///< rock area of the powder fragments, per the 1 m slice [m^2]
  double oversize_size = 0.0;           ///< threshold used [m]; 0 when the geometry is undefined
  std::optional<double> oversize_fraction;  ///< [-]
  double zone_mass = 0.0;               ///< mass of the blasted zone's disks [kg]
  std::int64_t zone_particles = 0;      ///< disks in the blasted zone
  double zone_lateral_margin = 0.0;     ///< S/2, or B for one hole [m]
  std::vector<PassingPoint> passing;    ///< over the zone, ascending sizes; empty when undefined
  std::vector<double> fragment_size;    ///< d of each fragment (rock area, see above) [m]
  std::int64_t unbonded_particles = 0;  ///< disks left out: no bond at t = 0
  std::string problem;                  ///< why the zone figures are empty ("" when defined)
};

/// d = sqrt(4 A / pi) with A = solid_area / (1 - porosity) [m].
double fragment_rock_size(double solid_area, double porosity);

/// The smallest size d of the curve with P(d) >= fraction, e.g. d50 at 0.5 [m]; empty if none.
std::optional<double> passing_size(const std::vector<PassingPoint>& curve, double fraction);

/// The metrics of the broken state: `reference` holds the disks at t = 0 (positions, radii,
/// masses), `bonds` their bonds with the breaks, `fragments` the clusters over the intact bonds
/// (dem::bonded_fragments), `porosity` the packing's, `holes` the charged holes and `geometry`
/// the blast's (dem::blast_geometry). Throws InputError for negative thresholds.
BlastMetrics blast_metrics(const ParticleSet& reference, const BondSet& bonds, const ParticleFragments& fragments,
                           double porosity, const std::vector<BlastHole>& holes, const BlastGeometry& geometry,
                           const BlastMetricsOptions& options = {});

}  // namespace brisance::dem
