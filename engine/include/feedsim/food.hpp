// Food: the meal as dynamic spheres on the plate (scene field `food`), and where each particle
// is (its fate). Model and parameters: docs/food.md. Frames: world, z up; m, kg, s.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "feedsim/error.hpp"
#include "feedsim/plate.hpp"

namespace feedsim {

// The food on the plate at the start (the paper's oatmeal, Section VI).
struct FoodDef {
  double volume_ml = 0.0;           // mL on the plate at start; 0 = no food. The paper's meal: 350 (1.5 cups)
  double diameter = 0.006;          // m: particle diameter
  double packing = 0.6;             // solid fraction of the heap: each particle stands for (pi/6) d^3 / packing of food
  double density = 1050.0;          // kg/m^3 of the food (cooked oatmeal): mass = density * volume per particle
  double friction = 0.9;            // Coulomb coefficient (particle-particle: its square, Bullet multiplies)
  double rolling_friction = 0.002;  // m: rolling resistance lever arm; oatmeal does not roll
  double spinning_friction = 0.002; // m: the same about the contact normal
  double cohesion = 6.0;            // pull between touching particles, and a particle and the spoon, in particle weights (0 = none)
  double spread = 0.85;             // heap radius at the bottom / plate inner radius
  double mouth_reach = 0.07;        // m: food on the spoon this near the mouth is taken (delivered)
  // The food touches the spoon and the pusher through rigid proxies welded to them
  // (SphereDef::proxy_links, docs/performance.md §4) instead of directly, as links of the arm's
  // chain. Faster, but it changes the scoop (measured there): off until the meal is re-tuned.
  bool utensil_proxies = false;
};

// Most particles a scene's food may have (the default meal has 1,857).
inline constexpr int kMaxFoodParticles = 20000;
// Checks every field and at most kMaxFoodParticles particles; the message names the field
// ("food.diameter must be > 0 (got 0)").
Status validate(const FoodDef& def, const std::string& prefix = "food");
// Volume of food one particle stands for (m^3).
double foodParticleVolume(const FoodDef& def);
// Particles for def.volume_ml (rounded to the nearest whole particle).
int foodParticleCount(const FoodDef& def);
// Mass of one particle (kg).
double foodParticleMass(const FoodDef& def);
// Starting centres (world, m) of foodParticleCount(def) particles heaped on the plate's floor
// (plate frame T_world_plate: floor top centre, z up): a mound of layers of a square lattice 2 %
// wider than a particle, the bottom disc def.spread of the plate's inner radius and each disc
// above 1.5 diameters smaller in radius, filled bottom-up and each layer from the axis out (a
// small amount is a flat disc in the middle), each particle resting in the hollow of four below
// it, with a jitter of 0.5 % of a diameter from `seed`. Deterministic.
std::vector<Eigen::Vector3d> foodLayout(const FoodDef& def, const PlateDef& plate, const Eigen::Isometry3d& T_world_plate,
                                        std::uint64_t seed);

}  // namespace feedsim
