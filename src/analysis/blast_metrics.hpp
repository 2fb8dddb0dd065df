// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Blast metrics of a broken state, one implementation for both engines (seed 004, section 4-1:
/// "a larger burden gives more back-break and larger pieces, a smaller burden more crushing and
/// powder"). The rock is a list of items (bonded particles' disks, FDEM triangles) measured where
/// they were at t = 0, so that thrown fragments count where they were cut out, and the cracks are
/// the t = 0 points of the broken links (a broken bond's contact point, a broken joint's midpoint).
/// Each engine's adapter builds the BlastState and resolves the engine's defaults
/// (dem/blast_metrics.hpp, analysis/fdem_blast_metrics.hpp); this file knows neither engine.
///
/// Back-break. The broken links' points are binned on a grid of square cells of side h (the
/// engine's crack resolution: consecutive broken links along a crack fall in the same or a
/// neighbouring cell), the grid laid from the lower-left corner of the state's bounds. The crack
/// zone is flood-filled from the cells that meet a charged hole grown by one cell (radius r + h)
/// through the cracked cells, 8-connected; back_break is the largest distance behind the hole row,
/// -s = -(c - p0) . normal, of a broken link in that zone (0 if none lies behind the row). Cracks
/// not linked to a hole by cracked cells, such as those at a wall or a boundary, do not count.
///
/// Fragment size. The adapter gives each fragment its size d = sqrt(4 A / pi), the diameter of the
/// disc of its rock area A, and each item the rock area it stands for. Items the adapter marks as
/// not counted (bonded particles: disks the packing left without any bond, fragments from t = 0
/// rather than broken rock) are left out of every figure below.
///
/// Powder. powdered_area = sum of the rock areas of the counted items, anywhere in the model, in
/// fragments with d below powder_size.
///
/// Blasted zone. The counted items in front of the back-break line (s >= -back_break, up to the
/// free face), and along the row within the end holes' centres extended by S/2 (by B for a single
/// hole, the crater's half-width for a 90 degree breakout angle). An unbroken burden is then one
/// fragment joined to the rock behind, and counts as oversize; the in-situ rock beyond the deepest
/// connected crack is left out.
///
/// Heave. With item velocities given: heave_velocity = Σ m v·n / Σ m over the zone's items, n the
/// row's normal towards the free face (the burden's mean throw: seed 000 compares it between
/// stemmed and unstemmed holes), and zone_kinetic_energy = ½ Σ m |v|² over them.
///
/// Oversize and passing curve. oversize_fraction = mass of the zone's items in fragments with d
/// above oversize_size / mass of the zone's items (default B/2: a piece half the burden across
/// means the burden broke into at most two across its depth; it scales with the model, from lab
/// blocks to benches; fix it when comparing burdens). The passing curve P(d) = mass of the zone's
/// items in fragments of size <= d / zone mass, a step at each fragment size; a fragment that
/// straddles the zone's edge counts with its items inside the zone only, at its whole size.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "analysis/blast_geometry.hpp"
#include "analysis/size_distribution.hpp"

namespace brisance::analysis {

/// Fraction of the burden above which a fragment is oversize by default [-].
inline constexpr double oversize_burden_fraction = 0.5;

/// A box [x_min, x_max] x [y_min, y_max] [m].
struct BlastBox {
  double x_min = 0.0, y_min = 0.0, x_max = 0.0, y_max = 0.0;
};

/// A broken state as the metrics read it: views of the adapter's arrays (see the file comment).
struct BlastState {
  std::span<const double> x, y;                ///< each item's position at t = 0 (disk centre, triangle centroid) [m]
  std::span<const double> mass;                ///< each item's mass [kg] (per the 1 m slice)
  std::span<const double> rock_area;           ///< rock area each item stands for [m^2]
  std::span<const std::int32_t> fragment;      ///< each item's fragment, an index into fragment_size
  std::span<const std::uint8_t> counted;       ///< per item, 0: left out of every figure; empty: every item counts
  std::span<const double> fragment_size;       ///< d of each fragment [m]
  std::span<const double> broken_x, broken_y;  ///< each broken link's point at t = 0 [m]
  std::span<const double> vx, vy;              ///< each item's velocity now [m/s]; empty: no heave figures
  BlastBox bounds;                             ///< holds every item and broken point: the crack grid's extent
};

/// The resolved thresholds: the adapters fill in their engine's defaults.
struct BlastThresholds {
  double powder_size = 0.0;    ///< [m], > 0
  double oversize_size = 0.0;  ///< [m]; <= 0: B/2
  double cell_size = 0.0;      ///< h of the crack grid [m], > 0
};

/// The metrics; an optional is empty when the blast geometry is undefined (`problem` says why).
struct BlastMetrics {
  double cell_size = 0.0;                     ///< h of the crack grid [m]
  std::int64_t connected_cracks = 0;          ///< broken links in the crack zone linked to a hole
  std::int64_t broken_links = 0;              ///< all broken links
  std::optional<double> back_break;           ///< [m]
  double powder_size = 0.0;                   ///< threshold used [m]
  double powdered_area = 0.0;                 ///< rock area of the powder fragments, per the 1 m slice [m^2]
  double oversize_size = 0.0;                 ///< threshold used [m]; 0 when the geometry is undefined
  std::optional<double> oversize_fraction;    ///< [-]
  double zone_mass = 0.0;                     ///< mass of the blasted zone's items [kg]
  std::int64_t zone_items = 0;                ///< items in the blasted zone
  std::optional<double> heave_velocity;       ///< the zone's mean velocity towards the free face [m/s]
  std::optional<double> zone_kinetic_energy;  ///< ½ Σ m |v|² of the zone's items [J/m]
  double zone_lateral_margin = 0.0;           ///< S/2, or B for one hole [m]
  std::vector<PassingPoint> passing;          ///< over the zone, ascending sizes; empty when undefined
  std::int64_t items_left_out = 0;            ///< items not counted
  std::string problem;                        ///< why the zone figures are empty ("" when defined)
};

/// The smallest size d of the curve with P(d) >= fraction, e.g. d50 at 0.5 [m] (the step curve's
/// own sizes, no interpolation); empty if none.
std::optional<double> passing_size(const std::vector<PassingPoint>& curve, double fraction);

/// Per broken link of `state`: 1 when its cell is in the crack zone linked to a charged hole at
/// the grid of cell size `cell_size` > 0 (see the file comment).
std::vector<std::uint8_t> connected_cracks(const BlastState& state, const std::vector<BlastHole>& holes, double cell_size);

/// The metrics of `state` with the charged `holes` and the blast's `geometry`. Throws InputError
/// for thresholds that are not finite, a powder size or cell size that is not positive, or arrays
/// of unequal lengths.
BlastMetrics blast_metrics(const BlastState& state, const std::vector<BlastHole>& holes, const BlastGeometry& geometry,
                           const BlastThresholds& thresholds);

}  // namespace brisance::analysis
