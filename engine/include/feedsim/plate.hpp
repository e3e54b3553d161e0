// The parametric plate: a round dish with a flat floor, a sloped inner wall and a rim.
// Frame: origin at the centre of the floor's top surface, z up. Units: metres, degrees for slope.
#pragma once

#include <string>
#include <vector>

#include "feedsim/error.hpp"
#include "feedsim/geom.hpp"

namespace feedsim {

// Plate definition with defaults (Box2D style); check with validate() before use.
struct PlateDef {
  double inner_radius = 0.105;   // radius of the floor where it meets the wall (m), > 0
  double rim_height = 0.035;     // height of the rim top above the floor (m), > 0
  double wall_slope_deg = 15.0;  // wall angle from vertical (deg), in [0, 60)
  double thickness = 0.006;      // floor and wall thickness (m), > 0
  double rim_width = 0.012;      // flat rim width outward of the wall top (m), >= 0
  int segments = 64;             // facets around (>= 16)
};

// Checks every field; the message names the field: "plate.inner_radius must be > 0 (got -1)".
Status validate(const PlateDef& def, const std::string& prefix = "plate");
// Radius of the wall's inner surface at the rim top (m): inner_radius + rim_height*tan(slope).
double plateTopRadius(const PlateDef& def);
// Builds the plate as named regions, each a closed-or-open triangle mesh in the plate frame:
// "floor" (top surface of the floor and the underside), "wall" (inner sloped wall), "rim"
// (rim top and outer side). Concave as a whole: static bodies use it as a triangle mesh.
std::vector<geom::TriMesh> makePlate(const PlateDef& def);

}  // namespace feedsim
