// The parametric plate declared in feedsim/plate.hpp: validation and the revolved dish mesh.
//
// Cross-section in the (r, z) half-plane, counter-clockwise (solid on the left), T = thickness,
// a = wall slope, Ri = inner_radius, Rt = plateTopRadius, H = rim_height, w = rim_width:
//   underside  (0, -T)      -> (Rb, -T)     region "floor"  (faces -z)
//   outer wall (Rb, -T)     -> (Ro, H)      region "rim"    (parallel to the inner wall)
//   rim top    (Ro, H)      -> (Rt, H)      region "rim"    (faces +z)
//   inner wall (Rt, H)      -> (Ri, 0)      region "wall"   (faces the plate centre)
//   floor top  (Ri, 0)      -> (0, 0)       region "floor"  (faces +z; food sits here)
// with Ro = Rt + T / cos(a) + w (the flat rim top spans the wall thickness plus w) and
// Rb = Ro - (H + T) tan(a) (so the wall is at least T thick, measured normal to it).
#include <cmath>
#include <limits>
#include <numbers>

#include "feedsim/plate.hpp"

namespace feedsim {
namespace {

struct ProfilePoint {
  double r;          // distance from the plate axis (m)
  double z;          // height above the floor top (m)
  int region;        // region of the band from this point to the next: 0 floor, 1 wall, 2 rim
};

constexpr int kFloorBands = 4;     // concentric bands on the floor top and on the underside
constexpr int kWallBands = 3;      // bands up the inner wall

double slopeRad(const PlateDef& def) { return def.wall_slope_deg * std::numbers::pi / 180.0; }

std::vector<ProfilePoint> profile(const PlateDef& def) {
  const double a = slopeRad(def), T = def.thickness, H = def.rim_height, Ri = def.inner_radius;
  const double Rt = plateTopRadius(def);
  const double Ro = Rt + T / std::cos(a) + def.rim_width;
  const double Rb = Ro - (H + T) * std::tan(a);
  std::vector<ProfilePoint> p;
  for (int k = 0; k < kFloorBands; ++k) p.push_back({Rb * k / kFloorBands, -T, 0});
  p.push_back({Rb, -T, 2});
  p.push_back({Ro, H, 2});
  for (int k = 0; k < kWallBands; ++k) {
    const double t = static_cast<double>(k) / kWallBands;
    p.push_back({Rt + (Ri - Rt) * t, H * (1.0 - t), 1});
  }
  for (int k = kFloorBands; k > 0; --k) p.push_back({Ri * k / kFloorBands, 0.0, 0});
  p.push_back({0.0, 0.0, 0});
  return p;
}

}  // namespace

Status validate(const PlateDef& def, const std::string& prefix) {
  if (Status e = checkReal(prefix, "inner_radius", def.inner_radius, def.inner_radius > 0, "must be > 0"); !e.ok()) return e;
  if (Status e = checkReal(prefix, "rim_height", def.rim_height, def.rim_height > 0, "must be > 0"); !e.ok()) return e;
  if (Status e = checkReal(prefix, "wall_slope_deg", def.wall_slope_deg, def.wall_slope_deg >= 0 && def.wall_slope_deg < 60,
                           "must be in [0, 60)");
      !e.ok())
    return e;
  if (Status e = checkReal(prefix, "thickness", def.thickness, def.thickness > 0, "must be > 0"); !e.ok()) return e;
  if (Status e = checkReal(prefix, "rim_width", def.rim_width, def.rim_width >= 0, "must be >= 0"); !e.ok()) return e;
  if (def.segments < 16) return fieldError(prefix, "segments", "must be >= 16", std::to_string(def.segments));
  return {};
}

double plateTopRadius(const PlateDef& def) {
  return def.inner_radius + def.rim_height * std::tan(slopeRad(def));
}

std::vector<geom::TriMesh> makePlate(const PlateDef& def) {
  if (!validate(def).ok()) return {};  // invalid definitions give no mesh (callers validate first)
  const std::vector<ProfilePoint> p = profile(def);
  const int n = static_cast<int>(p.size());
  const int seg = def.segments;

  // One shared vertex set for the whole solid (south pole, rings, north pole), so the regions
  // together are exactly closed; the bands are then split into the three regions.
  std::vector<Eigen::Vector3d> verts;
  verts.emplace_back(0.0, 0.0, p.front().z);
  for (int k = 1; k < n - 1; ++k) {
    for (int j = 0; j < seg; ++j) {
      const double ang = 2.0 * std::numbers::pi * j / seg;
      const size_t kk = static_cast<size_t>(k);
      verts.emplace_back(p[kk].r * std::cos(ang), p[kk].r * std::sin(ang), p[kk].z);
    }
  }
  const int north = static_cast<int>(verts.size());
  verts.emplace_back(0.0, 0.0, p.back().z);
  auto ring = [seg](int k, int j) { return 1 + (k - 1) * seg + (j % seg); };

  std::array<std::vector<std::array<int, 3>>, 3> tris;
  for (int k = 0; k < n - 1; ++k) {
    auto& out = tris[static_cast<size_t>(p[static_cast<size_t>(k)].region)];
    for (int j = 0; j < seg; ++j) {
      if (k == 0) {
        out.push_back({0, ring(1, j + 1), ring(1, j)});
      } else if (k == n - 2) {
        out.push_back({north, ring(k, j), ring(k, j + 1)});
      } else {
        const int a = ring(k, j), b = ring(k, j + 1), c = ring(k + 1, j + 1), d = ring(k + 1, j);
        out.push_back({a, b, c});
        out.push_back({a, c, d});
      }
    }
  }

  static constexpr std::array<const char*, 3> kNames = {"floor", "wall", "rim"};
  std::vector<geom::TriMesh> regions;
  for (size_t r = 0; r < 3; ++r) {
    geom::TriMesh m;
    m.name = kNames[r];
    std::vector<int> remap(verts.size(), -1);
    for (const auto& t : tris[r]) {
      std::array<int, 3> local{};
      for (size_t i = 0; i < 3; ++i) {
        int& idx = remap[static_cast<size_t>(t[i])];
        if (idx < 0) {
          idx = static_cast<int>(m.vertices.size());
          m.vertices.push_back(verts[static_cast<size_t>(t[i])]);
        }
        local[i] = idx;
      }
      m.triangles.push_back(local);
    }
    regions.push_back(std::move(m));
  }
  return regions;
}

}  // namespace feedsim
