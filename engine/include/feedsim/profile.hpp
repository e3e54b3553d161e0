// User profiles: what the initialization step recorded (paper Section III.A), saved so that the
// next session reuses it. A text file of `key = value` lines; `#` starts a comment (whole line or
// after a value); blank lines allowed; each key at most once, every key optional:
//   mouth.xyz      = x y z                 mouth position (world, m)
//   mouth.rpy      = roll pitch yaw        mouth orientation (rad), R = Rz(yaw) Ry(pitch) Rx(roll)
//   mouth.rotation = r00 r01 r02 r10 r11 r12 r20 r21 r22
//                                          the same as a row-major rotation matrix (world <- mouth)
//   plate.centre   = x y z                 plate centre (world, m)
//   plate.radius   = r                     plate inner radius (m), > 0
// A mouth needs mouth.xyz; its orientation is mouth.rpy or mouth.rotation (not both), identity
// if neither. saveProfile writes mouth.rotation (plus an rpy comment for people), numbers as
// shortest round-trip text, so loadProfile(saveProfile(p)) == p bit for bit.
// Errors read "FILE:LINE: message", e.g. "me.profile:3: plate.radius needs 1 number (got 2)".
#pragma once

#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "feedsim/error.hpp"

namespace feedsim {

// What a user profile may hold; an empty optional means "not recorded yet".
struct UserProfile {
  std::optional<Eigen::Isometry3d> mouth;       // T_world_mouth (m)
  std::optional<Eigen::Vector3d> plate_centre;  // plate centre in the world (m)
  std::optional<double> plate_radius;           // plate inner radius (m), > 0
};

// Same fields set to the same values (exact ==; the mouth compared as its 4x4 matrix).
bool operator==(const UserProfile& a, const UserProfile& b);

// Reads a profile; a missing file is an empty profile (not an error). Errors: "PATH:LINE: what"
// for a malformed line, "PATH: cannot read profile" for an unreadable file.
Result<UserProfile> loadProfile(const std::string& path);
// Parses profile text; `source` names it in errors ("SOURCE:LINE: what").
Result<UserProfile> parseProfile(const std::string& text, const std::string& source);
// The text saveProfile writes; the same refusals, naming `source`.
Result<std::string> formatProfile(const UserProfile& profile, const std::string& source);
// Writes `profile` to `path` (replacing it via a temporary file beside it). Refuses non-finite
// numbers, a radius <= 0 or a mouth rotation that is not orthonormal: "PATH: what".
Status saveProfile(const std::string& path, const UserProfile& profile);

}  // namespace feedsim
