// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Seed 000's fracture model: Rankine (maximum principal stress) plasticity with linear softening
/// in each triangle, regularised by the element's characteristic length so that the energy a crack
/// dissipates per unit length is G_f whatever the element size (seed 000 section 2, eq. 2.1 and
/// Fig. 2; Munjiza 1992; the crack-band argument of Bažant and Oh 1983).
///
/// In one triangle with elastic strain E_e = E − E_p (Green strain minus the plastic strain, both
/// in the reference frame) and stress S = λ tr(E_e) I + 2μ E_e:
///  * the yield function is f = S₁ − σ_t(κ) for each principal stress S_i (the Rankine surface and
///    its corner), with associated flow ΔE_p = Σ Δγ_i n_i ⊗ n_i along the principal directions n_i
///    and isotropic softening κ = Σ γ_i (the effective plastic strain: the damage variable);
///  * σ_t(κ) = max(0, f_t − H κ) with H = f_t² l_c / (2 G_f), so that the work of softening to
///    zero stress is ∫σ_t dκ = f_t κ_u / 2 = G_f / l_c per unit volume, κ_u = 2 G_f/(f_t l_c)
///    (seed 000 eq. 2.1 with l_c = √A): the element dissipates G_f A / l_c;
///  * backward-Euler return mapping in principal space (Simo and Hughes 1998, ch. 3; de Borst and
///    Feenstra 1990, "Studies in anisotropic plasticity with reference to the Hill criterion",
///    for the Rankine corner), exact for linear softening, with the branch change at κ_u solved
///    exactly;
///  * beyond κ_u the element carries no tension in any direction (an open crack that still takes
///    compression and shear); the solver then releases the joint of the edge that lies closest to
///    the crack plane (fdem/solver_rankine.cpp).
///
/// The characteristic length l_c: seed 000 takes √A. A crack crossing a band of elements one
/// element thick dissipates G_f × length only when Σ A / l_c over the band equals the length,
/// i.e. when l_c is the band's width measured along the crack normal; √A misses that by the
/// element's shape (by √2 for a band of right triangles, 1.32 for equilateral ones). So the
/// default is Oliver's (1989) projected length: the element's extent along the principal
/// direction n₁ at the onset of softening; `sqrt_area` keeps the seed's choice.
///
/// Snap-back: the element's stress–strain branch has slope −M H/(M − H) (M = λ + 2μ), which
/// turns back for H ≥ M; an element larger than G_f M / f_t² is given the lower strength
/// √(G_f M / l_c), for which H = M/2, keeping its fracture energy G_f A/l_c (Bažant and Oh's
/// strength reduction for large elements; counted in the summary).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string_view>
#include <vector>

namespace brisance::fracture {

/// Which characteristic length regularises the softening.
enum class CharacteristicLength : std::uint8_t {
  projected,  ///< extent of the element along the principal direction at onset (Oliver 1989)
  sqrt_area,  ///< √A (seed 000 eq. 2.1)
};
inline constexpr std::string_view characteristic_length_names[] = {"projected", "sqrt_area"};

/// Scenario parameters of the Rankine model.
struct RankineParameters {
  double tensile_strength = 0.0;  ///< f_t [Pa]
  double fracture_energy = 0.0;   ///< G_f [J/m²]
  CharacteristicLength length = CharacteristicLength::projected;
  /// Per triangle of the split mesh, a factor on its f_t (after the random variation); empty: 1.
  std::vector<double> element_strength_factor;
};

/// The softening state of one element for the return mapping.
struct SofteningBranch {
  double strength;           ///< f_t,e [Pa]
  double softening_modulus;  ///< H [Pa]
  double ultimate;           ///< κ_u = f_t,e / H [-]
  /// σ_t(κ) [Pa].
  double yield(double kappa) const { return kappa >= ultimate ? 0.0 : strength - softening_modulus * kappa; }
  /// ∫₀^κ σ_t dκ' [J/m³]: the plastic work per unit volume of softening to κ.
  double work(double kappa) const {
    const double k = std::min(kappa, ultimate);
    return strength * k - 0.5 * softening_modulus * k * k;
  }
};

/// The branch of an element of characteristic length l_c [m] with strength f_t, fracture energy
/// G_f and constrained modulus M = λ + 2μ, with the strength reduction for large elements.
inline SofteningBranch softening_branch(double strength, double fracture_energy, double length, double constrained_modulus) {
  const double largest = std::sqrt(fracture_energy * constrained_modulus / length);
  const double f = std::min(strength, largest);
  const double h = f * f * length / (2.0 * fracture_energy);
  return {f, h, f / h};
}

/// Principal stresses S₁ ≥ S₂ of a symmetric 2×2 tensor and the direction (c, s) of S₁.
struct Principal {
  double first, second;
  double cosine, sine;
};

inline Principal principal(double s00, double s01, double s11) {
  const double centre = 0.5 * (s00 + s11), half = 0.5 * (s00 - s11);
  const double radius = std::hypot(half, s01);
  if (radius == 0.0) return {centre, centre, 1.0, 0.0};
  // (cos 2θ, sin 2θ) = (half, s01)/radius, then the half angle: stable for every θ.
  const double cos2 = half / radius, sin2 = s01 / radius;
  double c = std::sqrt(std::max(0.0, 0.5 * (1.0 + cos2)));
  double s = std::sqrt(std::max(0.0, 0.5 * (1.0 - cos2)));
  if (sin2 < 0.0) s = -s;
  return {centre + radius, centre - radius, c, s};
}

/// Result of one return mapping: the corrected stress, the plastic strain increment (reference
/// frame) and the growth of κ.
struct RankineReturn {
  double s00, s01, s11;
  double plastic00, plastic01, plastic11;
  double kappa_increment;
};

/// Returns the trial stress (s00, s01, s11) of an element at κ onto the Rankine surface of
/// `branch`, with λ, μ the Lamé constants. Assumes the trial stress violates it (S₁ > σ_t(κ)).
inline RankineReturn rankine_return(double s00, double s01, double s11, double kappa, const SofteningBranch& branch,
                                    double lambda, double mu) {
  const Principal p = principal(s00, s01, s11);
  const double m = lambda + 2.0 * mu;
  // One active surface: S₁ − M Δγ = σ_t(κ + Δγ); past κ_u within the step, the end of the
  // branch (σ_t = 0, no more softening) is the exact solution, Δγ = S₁/M.
  const double modulus = kappa < branch.ultimate ? branch.softening_modulus : 0.0;
  const double on_branch = (p.first - branch.yield(kappa)) / (m - modulus);
  double first = kappa + on_branch > branch.ultimate ? p.first / m : on_branch;
  double second = 0.0;
  if (p.second - lambda * first > branch.yield(kappa + first)) {
    // Both principal stresses exceed the surface: the corner, S₁' = S₂' = σ_t(κ + Δγ₁ + Δγ₂),
    // with Δγ₁ − Δγ₂ = (S₁ − S₂)/(2μ) and Σ = Δγ₁ + Δγ₂ from the sum of the two.
    const double difference = (p.first - p.second) / (2.0 * mu);
    const double twice_bulk = 2.0 * (lambda + mu);
    double sum = (p.first + p.second - 2.0 * branch.yield(kappa)) / (twice_bulk - 2.0 * modulus);
    if (kappa + sum > branch.ultimate) sum = (p.first + p.second) / twice_bulk;
    first = 0.5 * (sum + difference);
    second = 0.5 * (sum - difference);
  }
  const double new_first = p.first - m * first - lambda * second;
  const double new_second = p.second - lambda * first - m * second;
  const double cc = p.cosine * p.cosine, ss = p.sine * p.sine, cs = p.cosine * p.sine;
  return {new_first * cc + new_second * ss,
          (new_first - new_second) * cs,
          new_first * ss + new_second * cc,
          first * cc + second * ss,
          (first - second) * cs,
          first * ss + second * cc,
          first + second};
}

/// Per-element state of the Rankine model (structure of arrays, one entry per triangle).
struct RankineSet {
  std::vector<double> plastic00, plastic01, plastic11;  ///< E_p (reference frame) [-]
  std::vector<double> kappa;                            ///< κ [-]
  std::vector<double> strength;                         ///< f_t of each element before onset [Pa]
  /// σ_t(κ) of each element, f_t before onset: a trial stress above it yields [Pa].
  std::vector<double> threshold;
  std::vector<SofteningBranch> branch;  ///< set at the onset of softening (ultimate 0 before)
  std::vector<std::uint8_t> separated;  ///< its crack's joint has been released
  double fracture_energy = 0.0;         ///< G_f [J/m²]
  CharacteristicLength length = CharacteristicLength::projected;
  std::size_t size() const { return kappa.size(); }
  /// Damage κ/κ_u ∈ [0, 1] of element t (0 before onset).
  double damage(std::size_t t) const { return branch[t].ultimate > 0.0 ? std::min(1.0, kappa[t] / branch[t].ultimate) : 0.0; }
};

/// The state of `count` elements at rest, with f_t varied per element as joint strengths are
/// (normal, clipped to 0.05…3 times the mean, from `seed`) and then scaled by the per-element
/// factors. Throws InputError when the factors are not one per element, each finite and ≥ 0.
RankineSet make_rankine_set(std::size_t count, const RankineParameters& parameters, double strength_variation,
                            std::uint64_t seed);

/// Extent [m] of a triangle with reference corners (x_k, y_k) along the unit direction (c, s).
inline double projected_extent(const double* x, const double* y, double c, double s) {
  const double a = x[0] * c + y[0] * s, b = x[1] * c + y[1] * s, d = x[2] * c + y[2] * s;
  return std::max({a, b, d}) - std::min({a, b, d});
}

}  // namespace brisance::fracture
