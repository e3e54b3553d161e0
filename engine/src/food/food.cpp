// The food model: particle volume, mass and the starting heap.
#include "feedsim/food.hpp"

#include <algorithm>
#include <cmath>

#include "feedsim/number_text.hpp"

namespace feedsim {

namespace {

// splitmix64: a small deterministic generator for the layout's jitter.
struct SplitMix {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
};

}  // namespace

Status validate(const FoodDef& d, const std::string& p) {
  auto bad = [&](const char* field, const std::string& rule, double v) { return fieldError(p, field, "must be " + rule, shortestNumber(v)); };
  if (!(d.volume_ml >= 0.0 && d.volume_ml <= 5000.0)) return bad("volume_ml", "in [0, 5000] mL", d.volume_ml);
  if (!(d.diameter >= 0.002 && d.diameter <= 0.02)) return bad("diameter", "in [0.002, 0.02] m", d.diameter);
  if (!(d.packing > 0.1 && d.packing <= 0.74)) return bad("packing", "in (0.1, 0.74]", d.packing);
  if (!(d.density > 0.0)) return bad("density", "> 0 (kg/m^3)", d.density);
  if (!(d.friction >= 0.0)) return bad("friction", ">= 0", d.friction);
  if (!(d.rolling_friction >= 0.0)) return bad("rolling_friction", ">= 0 (m)", d.rolling_friction);
  if (!(d.spinning_friction >= 0.0)) return bad("spinning_friction", ">= 0 (m)", d.spinning_friction);
  if (!(d.cohesion >= 0.0 && d.cohesion <= 20.0)) return bad("cohesion", "in [0, 20] particle weights", d.cohesion);
  if (!(d.spread > 0.0 && d.spread <= 1.0)) return bad("spread", "in (0, 1]", d.spread);
  if (!(d.mouth_reach > 0.0)) return bad("mouth_reach", "> 0 (m)", d.mouth_reach);
  if (foodParticleCount(d) > kMaxFoodParticles)
    return Error{p + ": " + std::to_string(foodParticleCount(d)) + " particles (volume_ml " + shortestNumber(d.volume_ml) +
                 ", diameter " + shortestNumber(d.diameter) + ") are over the limit of " + std::to_string(kMaxFoodParticles)};
  return {};
}

double foodParticleVolume(const FoodDef& d) { return M_PI / 6.0 * d.diameter * d.diameter * d.diameter / d.packing; }

int foodParticleCount(const FoodDef& d) {
  return static_cast<int>(std::lround(d.volume_ml * 1e-6 / foodParticleVolume(d)));
}

double foodParticleMass(const FoodDef& d) { return d.density * foodParticleVolume(d); }

std::vector<Eigen::Vector3d> foodLayout(const FoodDef& d, const PlateDef& plate, const Eigen::Isometry3d& T_world_plate,
                                        std::uint64_t seed) {
  const size_t n = static_cast<size_t>(foodParticleCount(d));
  const double pitch = 1.02 * d.diameter, jitter = 0.005 * d.diameter, r = d.diameter / 2;
  const double widest = d.spread * plate.inner_radius, smallest = 2.0 * pitch;
  // Lattice sites of layer `layer` of a mound whose bottom disc has radius `bottom`, nearest the
  // axis first (ties in a fixed order), so that a layer that is not filled stays round.
  auto sites = [&](double bottom, int layer) {
    const double radius = std::max(bottom - layer * 1.5 * d.diameter, smallest) - r;
    const double offset = (layer % 2) * pitch / 2;  // alternate layers sit in the hollows
    const int k = static_cast<int>(std::floor(radius / pitch)) + 1;
    std::vector<Eigen::Vector2d> out;
    for (int i = -k; i <= k; ++i)
      for (int j = -k; j <= k; ++j) {
        const Eigen::Vector2d p(i * pitch + offset, j * pitch + offset);
        if (p.norm() <= radius) out.push_back(p);
      }
    std::stable_sort(out.begin(), out.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
      return a.squaredNorm() < b.squaredNorm();
    });
    return out;
  };
  const double bottom = widest;
  std::vector<Eigen::Vector3d> out;
  out.reserve(n);
  SplitMix rng{seed * 0x2545F4914F6CDD1Dull + 0x5EEDull};
  for (int layer = 0; out.size() < n; ++layer) {
    // each particle rests in the hollow of four below it (centres a diameter apart, 0.1 mm more
    // for the jitter)
    const double z = r + 1e-5 + layer * (std::sqrt(d.diameter * d.diameter - pitch * pitch / 2) + 1e-4);
    for (const Eigen::Vector2d& p : sites(bottom, layer)) {
      if (out.size() == n) break;
      const double jx = (rng.uniform() - 0.5) * 2 * jitter, jy = (rng.uniform() - 0.5) * 2 * jitter;
      out.push_back(T_world_plate * Eigen::Vector3d(p.x() + jx, p.y() + jy, z));
    }
  }
  return out;
}

}  // namespace feedsim
