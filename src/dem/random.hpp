// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Platform-independent random numbers for packings: core/random.hpp, named in brisance::dem.
#include "core/random.hpp"

namespace brisance::dem {

using brisance::uniform_between;
using brisance::uniform_unit;

}  // namespace brisance::dem
