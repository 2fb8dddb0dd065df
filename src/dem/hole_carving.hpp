// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Holes cut into a finished packing, as PFC users make blast holes: the specimen is made whole
/// and the disks inside each hole are deleted (Itasca's "ball delete range"), so that one packing
/// of a bench serves every hole layout of a burden and spacing study. The alternative, a packing
/// made around rigid hole walls (dem/packing.hpp, `holes = "walls"`), gives smooth hole walls but
/// needs a new genesis for every layout.
///
/// Carving hole h of centre c and radius a:
///  - deletes every disk whose centre lies inside the circle, |x - c| < a: disks straddling the
///    circle stay when their centre is outside, so the void's area is pi a^2 on average (a disk
///    half inside is kept or deleted with equal chance);
///  - marks as lining the hole (boundary index hole_boundary(shape, h)) every remaining disk seen
///    from the hole's centre: the first disk hit by one of `rays_per_hole` rays cast from c at
///    equal angles. These are the disks with an exposed arc, the ones the products press on; the
///    ring of disks reaching the circle alone leaves gaps (about half its circumference) through
///    which disks further out are exposed. dem/hole_pressure.hpp shares the circumference among
///    the lining disks by angle, so the force on the wall is p 2 pi a t whatever the roughness.
/// The disks' order is kept; the area becomes the region's area less the holes and the porosity
/// is recomputed, 1 - sum pi R^2 / A. The locked-in stress of genesis (0.1 MPa) is released around
/// the hole; it is four orders below a blast's wall pressure.
#include <vector>

#include "dem/packing.hpp"

namespace brisance::dem {

/// The packing `whole` (made without holes) with `holes` carved out as described above. Throws
/// InputError when `whole` already has holes, a hole does not lie inside the shape, or no disk
/// lines a hole.
Packing carve_holes(const Packing& whole, const std::vector<PackingHole>& holes, int rays_per_hole = 3600);

}  // namespace brisance::dem
