// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The muckpile of an FDEM run (analysis/muckpile.hpp): the rock's upper surface before and after
/// as muckpile.csv and muckpile.png, and summary.json's "muckpile" object.
#include <filesystem>
#include <nlohmann/json_fwd.hpp>

#include "fdem/solver.hpp"
#include "scenario/scenario.hpp"

namespace brisance::output {

/// True when a run writes its muckpile: with [gravity] or a polygon domain (a bench section).
bool writes_muckpile(const scenario::Scenario& scenario);

/// Writes muckpile.csv (x, the surface at the start and at the end, NaN where no rock) and
/// muckpile.png into `folder`, the surface sampled every mesh.size_max over the rock's extent, and
/// returns {"columns", "spacing", "largest_displacement", "throw"}: the largest displacement of any
/// node [m] and, with a named [blast] free_face of a polygon, the largest towards it (along its
/// outward normal) [m] (null otherwise).
nlohmann::json write_muckpile(const scenario::Scenario& scenario, const fdem::Solver& solver,
                              const std::filesystem::path& folder);

}  // namespace brisance::output
