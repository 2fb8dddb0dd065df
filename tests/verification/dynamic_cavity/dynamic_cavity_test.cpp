// SPDX-License-Identifier: GPL-3.0-or-later
// Catalogue W4: a cylindrical cavity (a = 50 mm) in seed 001's sandstone, loaded by seed 001's wall
// pulse p(t) = 4 p_m (2^(−t/t_r) − 4^(−t/t_r)), t_r = 25 µs (elastic, no damping, non-reflecting
// rim). The peak radial velocity and radial stress at 2a, 4a and 8a are compared with the exact
// plane-strain response, computed here by an independent 1D axisymmetric finite-difference
// solution (axisymmetric_reference.hpp), itself checked against the catalogue's closed-form step
// response. Tolerances are the catalogue's: 3 % at r ≥ 4a, 5 % at 2a, arrival within 1 %.
//
// What the mesh must resolve (measured with DISABLED_DispersionTable, docs/verification.md): the
// error of the peaks is the lumped-mass CST's dispersion, not the wall load or the probes (at 2a it
// is within 1.5 % on every mesh, the energy flux ∫v² dt agrees to 0.1 %, the time step has no
// effect). At 10a it is +9.5 % on a uniform 5 mm mesh, +3.3 % at 3.5 mm and +2.3 % at 2.5 mm; a
// smooth pulse (t² start) gives +2.8 % at 5 mm, so most of it is the eq. 6 pulse's kink at t = 0.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "explosive/pressure_history.hpp"
#include "verification/dynamic_cavity/axisymmetric_reference.hpp"
#include "verification/verification_support.hpp"

namespace brisance::verification {
namespace {

constexpr double cavity_radius = 0.05;
constexpr int probes_per_ring = 16;
const double shear_modulus = 18e9 / (2.0 * 1.17);
const double lame_lambda = 18e9 * 0.17 / (1.17 * 0.66);

/// Peaks of one ring of probes (angular means) and of the reference at the same radius.
struct RingPeaks {
  double ratio;  ///< r / a
  double velocity, radial, arrival;
  double reference_velocity, reference_radial, reference_arrival;
};

/// First time a signal reaches `fraction` of its peak [s].
double arrival_time(const std::vector<double>& time, const std::vector<double>& signal, double fraction) {
  const double peak = *std::max_element(signal.begin(), signal.end());
  return crossing_time(time, signal, fraction * peak);
}

/// The pulse on a disc of `diameter` meshed uniformly at `element_size`, probes on rings at `ratios` · a.
std::vector<RingPeaks> cavity_peaks(const std::string& element_size, double diameter, const std::vector<double>& ratios,
                                    bool smooth_pulse = false) {
  const explosive::ExponentialPulse seed_pulse{1e6, 25e-6};
  const explosive::PowerExponentialPulse smooth{1e6, 2.0, 8e4};  // peak 1 MPa at 25 µs, p ∝ t² at the start
  std::string text = std::string(sandstone_toml) + "[domain]\nshape = \"disc\"\ndiameter = " + std::to_string(diameter) + R"(
[[hole]]
name = "hole"
diameter = 0.1
charge = "pulse"
[[pressure]]
name = "pulse"
)" +
                     (smooth_pulse ? "shape = \"power_exponential\"\namplitude = \"1 MPa\"\nexponent = 2\ndecay_rate = 80000\n"
                                   : "shape = \"exponential_pulse\"\npeak = \"1 MPa\"\nrise_time = \"25 us\"\n") +
                     "[mesh]\nsize_at_holes = \"" + element_size + "\"\nsize_max = \"" + element_size + R"("
[boundary]
outer = "non_reflecting"
[run]
time_step_safety = 0.5
)";
  const double cp = std::sqrt((lame_lambda + 2.0 * shear_modulus) / 2825.0);
  const double last_ratio = *std::max_element(ratios.begin(), ratios.end());
  // Long enough for the pulse's main phase (≈ 6 t_r) to pass the outermost ring.
  const double end_time = (last_ratio - 1.0) * cavity_radius / cp + 150e-6;
  text += "end_time = " + std::to_string(end_time) + "\n";
  for (double ratio : ratios)
    for (int k = 0; k < probes_per_ring; ++k) {
      // Offset so that no probe sits on a symmetry line of the mesher.
      const double angle = (k + 0.37) * 2.0 * M_PI / probes_per_ring;
      text += "[[probe]]\nname = \"r" + std::to_string(static_cast<int>(ratio)) + "_" + std::to_string(k) +
              "\"\nx = " + std::to_string(ratio * cavity_radius * std::cos(angle)) +
              "\ny = " + std::to_string(ratio * cavity_radius * std::sin(angle)) + "\n";
    }
  Case c(text);
  analysis::ProbeSet probes(c.scenario.probes, c.solver);
  std::vector<analysis::ProbeSample> samples;
  std::vector<double> time;
  std::vector<std::vector<double>> velocity(ratios.size()), radial(ratios.size());
  c.run([&] {
    probes.sample(c.solver, samples);
    time.push_back(c.solver.time());
    for (std::size_t ring = 0; ring < ratios.size(); ++ring) {
      double v = 0.0, s = 0.0;
      for (int k = 0; k < probes_per_ring; ++k) {
        const auto& probe = c.scenario.probes[ring * probes_per_ring + k];
        const auto& sample = samples[ring * probes_per_ring + k];
        const double r = std::hypot(probe.x, probe.y), cosine = probe.x / r, sine = probe.y / r;
        v += sample.vx * cosine + sample.vy * sine;
        s += sample.sxx * cosine * cosine + sample.syy * sine * sine + 2.0 * sample.sxy * sine * cosine;
      }
      // Angular means: the exact field is axisymmetric; averaging removes the orientation noise of
      // single CST elements, not the mesh's dispersion (which is the same on every ray).
      velocity[ring].push_back(v / probes_per_ring);
      radial[ring].push_back(s / probes_per_ring);
    }
  });

  std::vector<double> radii;
  for (double ratio : ratios) radii.push_back(ratio * cavity_radius);
  auto wall = [&](double t) { return smooth_pulse ? smooth(t) : seed_pulse(t); };
  const CavityHistory reference =
      axisymmetric_cavity(2825.0, lame_lambda, shear_modulus, cavity_radius, wall, radii, end_time, 0.1e-6);
  std::vector<RingPeaks> peaks;
  for (std::size_t ring = 0; ring < ratios.size(); ++ring) {
    std::vector<double> compression(radial[ring].size()), reference_compression(reference.radial[ring].size());
    std::transform(radial[ring].begin(), radial[ring].end(), compression.begin(), [](double s) { return -s; });
    std::transform(reference.radial[ring].begin(), reference.radial[ring].end(), reference_compression.begin(),
                   [](double s) { return -s; });
    peaks.push_back({ratios[ring], *std::max_element(velocity[ring].begin(), velocity[ring].end()),
                     *std::max_element(compression.begin(), compression.end()), arrival_time(time, velocity[ring], 0.1),
                     *std::max_element(reference.velocity[ring].begin(), reference.velocity[ring].end()),
                     *std::max_element(reference_compression.begin(), reference_compression.end()),
                     arrival_time(reference.time, reference.velocity[ring], 0.1)});
  }
  return peaks;
}

TEST(DynamicCavityReference, MatchesTheClosedFormStepResponse) {
  // Catalogue W4, step load P = 1 MPa: maximum hoop stress +0.35675 P at 2a (t ≈ 81.3 µs) and
  // +0.0834 P at 5a (t ≈ 137 µs); the static (Lamé) hoop stress at 2a is +0.25 P.
  const CavityHistory step = axisymmetric_cavity(
      2825.0, lame_lambda, shear_modulus, cavity_radius, [](double t) { return t > 0.0 ? 1e6 : 0.0; },
      {2 * cavity_radius, 5 * cavity_radius}, 0.3e-3, 0.1e-6);
  const auto at_2a = std::max_element(step.hoop[0].begin(), step.hoop[0].end());
  const auto at_5a = std::max_element(step.hoop[1].begin(), step.hoop[1].end());
  // The step's discontinuous front costs the grid ~0.1 % at 2a and ~0.7 % at 5a (first order there).
  EXPECT_NEAR(*at_2a / 1e6, 0.35675, 0.002);
  EXPECT_NEAR(step.time[at_2a - step.hoop[0].begin()] * 1e6, 81.3, 1.5);
  EXPECT_NEAR(*at_5a / 1e6, 0.0834, 0.001);
  EXPECT_NEAR(step.time[at_5a - step.hoop[1].begin()] * 1e6, 137.0, 2.0);
}

TEST(DynamicCavity, SeedPulsePeaksMatchTheExactSolution) {
  // Uniform 2.5 mm (the pulse's rise length c_p t_r = 65 mm over 26 elements), a 1 m disc: the
  // rim's (small) dashpot reflection reaches 8a only after the peaks have passed.
  const double cp = std::sqrt((lame_lambda + 2.0 * shear_modulus) / 2825.0);
  for (const RingPeaks& ring : cavity_peaks("2.5 mm", 1.0, {2.0, 4.0, 8.0})) {
    const double tolerance = ring.ratio < 3.0 ? 0.05 : 0.03;
    EXPECT_NEAR(ring.velocity / ring.reference_velocity, 1.0, tolerance) << "peak v_r at r = " << ring.ratio << " a";
    EXPECT_NEAR(ring.radial / ring.reference_radial, 1.0, tolerance) << "peak σ_r at r = " << ring.ratio << " a";
    // Arrival: 1 % of the travel time, or half an element's transit where that is longer (the
    // front is smeared over an element; at 2a half of 2.5 mm is 2.5 % of the 50 mm travelled).
    const double travel = (ring.ratio - 1.0) * cavity_radius / cp;
    EXPECT_NEAR(ring.arrival, ring.reference_arrival, std::max(0.01 * travel, 0.5 * 2.5e-3 / cp))
        << "arrival at r = " << ring.ratio << " a";
    std::printf("r = %.0f a: v_r %+.2f %%, sigma_r %+.2f %%, arrival %+.2f us\n", ring.ratio,
                100.0 * (ring.velocity / ring.reference_velocity - 1.0), 100.0 * (ring.radial / ring.reference_radial - 1.0),
                1e6 * (ring.arrival - ring.reference_arrival));
  }
}

// The dispersion table of docs/verification.md (slow: ~2 min). Run with
//   build/tests/verification_tests --gtest_also_run_disabled_tests --gtest_filter='*DispersionTable*'
TEST(DynamicCavity, DISABLED_DispersionTable) {
  std::printf("| pulse | element | r/a | v_r error | sigma_r error |\n|---|---|---|---|---|\n");
  for (bool smooth : {false, true})
    for (const char* size : {"10 mm", "5 mm", "3.5 mm", "2.5 mm"}) {
      if (smooth && std::string(size) != "5 mm") continue;
      for (const RingPeaks& ring : cavity_peaks(size, 1.15, {2.0, 4.0, 10.0}, smooth))
        std::printf("| %s | %s | %.0f | %+.1f %% | %+.1f %% |\n", smooth ? "t^2 start" : "seed 001 eq. 6", size, ring.ratio,
                    100.0 * (ring.velocity / ring.reference_velocity - 1.0), 100.0 * (ring.radial / ring.reference_radial - 1.0));
    }
}

}  // namespace
}  // namespace brisance::verification
