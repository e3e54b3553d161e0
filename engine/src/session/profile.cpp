// User profile files: `key = value` lines -> UserProfile and back.
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "feedsim/profile.hpp"

#include "feedsim/atomic_file.hpp"
#include "feedsim/rpy.hpp"
#include "core/text.hpp"
#include "feedsim/number_text.hpp"

namespace fs = std::filesystem;

namespace feedsim {

namespace {

enum Field { kMouthXyz, kMouthRpy, kMouthRotation, kPlateCentre, kPlateRadius, kFieldCount };

struct FieldInfo {
  const char* name;
  std::size_t count;  // numbers in the value
};

constexpr std::array<FieldInfo, kFieldCount> kFields{{
    {"mouth.xyz", 3}, {"mouth.rpy", 3}, {"mouth.rotation", 9}, {"plate.centre", 3}, {"plate.radius", 1}}};

const char* kExpectedKeys = "expected mouth.xyz, mouth.rpy, mouth.rotation, plate.centre or plate.radius";

using text::isBlank;
using text::trim;

// Numbers of a value, or an error message naming the bad one or the wrong count.
std::string parseNumbers(std::string_view value, const FieldInfo& f, std::vector<double>& out) {
  std::size_t i = 0;
  while (i < value.size()) {
    while (i < value.size() && isBlank(value[i])) ++i;
    std::size_t j = i;
    while (j < value.size() && !isBlank(value[j])) ++j;
    if (j == i) break;
    const std::string_view tok = value.substr(i, j - i);
    double v = 0.0;
    const auto r = std::from_chars(tok.data(), tok.data() + tok.size(), v);
    if (r.ec != std::errc() || r.ptr != tok.data() + tok.size() || !std::isfinite(v))
      return "bad number '" + std::string(tok) + "' in " + f.name;
    out.push_back(v + 0.0);
    i = j;
  }
  if (out.size() != f.count)
    return std::string(f.name) + " needs " + std::to_string(f.count) + (f.count == 1 ? " number" : " numbers") +
           " (got " + std::to_string(out.size()) + ")";
  return "";
}

bool isRotation(const Eigen::Matrix3d& R) {
  return R.allFinite() && (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= 1e-6 &&
         R.determinant() > 0.0;
}

std::string numbers(const double* v, int n) {
  std::string s;
  for (int i = 0; i < n; ++i) s += (i ? " " : "") + shortestNumber(v[i]);
  return s;
}

}  // namespace

bool operator==(const UserProfile& a, const UserProfile& b) {
  if (a.mouth.has_value() != b.mouth.has_value()) return false;
  if (a.mouth && a.mouth->matrix() != b.mouth->matrix()) return false;
  return a.plate_centre == b.plate_centre && a.plate_radius == b.plate_radius;
}

Result<UserProfile> loadProfile(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec) && !ec) return UserProfile{};
  std::ifstream in(path, std::ios::binary);
  if (!in || fs::is_directory(path, ec)) return fail(path, "cannot read profile");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return fail(path, "cannot read profile");
  return parseProfile(text.str(), path);
}

Result<UserProfile> parseProfile(const std::string& text, const std::string& path) {
  std::istringstream in(text);
  std::array<int, kFieldCount> seen{};  // line of each key, 0 = absent
  std::array<std::vector<double>, kFieldCount> value;
  std::string raw;
  for (int line = 1; std::getline(in, raw); ++line) {
    std::string_view s(raw);
    if (const std::size_t hash = s.find('#'); hash != std::string_view::npos) s = s.substr(0, hash);
    s = trim(s);
    if (s.empty()) continue;
    const std::size_t eq = s.find('=');
    if (eq == std::string_view::npos || trim(s.substr(0, eq)).empty())
      return fail(path, line, "expected KEY = VALUE");
    const std::string_view key = trim(s.substr(0, eq));
    int field = -1;
    for (int f = 0; f < kFieldCount; ++f)
      if (key == kFields[static_cast<std::size_t>(f)].name) field = f;
    if (field < 0) return fail(path, line, "unknown key '" + std::string(key) + "' (" + kExpectedKeys + ")");
    const auto fi = static_cast<std::size_t>(field);
    if (seen[fi])
      return fail(path, line, "duplicate key '" + std::string(key) + "' (first on line " + std::to_string(seen[fi]) + ")");
    seen[fi] = line;
    if (const std::string msg = parseNumbers(s.substr(eq + 1), kFields[fi], value[fi]); !msg.empty())
      return fail(path, line, msg);
    if (field == kPlateRadius && !(value[fi][0] > 0.0))
      return fail(path, line, "plate.radius must be > 0 (got " + shortestNumber(value[fi][0]) + ")");
    if (field == kMouthRotation &&
        !isRotation(Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(value[fi].data())))
      return fail(path, line, "mouth.rotation is not a rotation matrix (orthonormal rows, determinant +1)");
  }
  if (seen[kMouthRpy] && seen[kMouthRotation])
    return fail(path, std::max(seen[kMouthRpy], seen[kMouthRotation]), "mouth.rpy and mouth.rotation both given: use one");
  for (const Field f : {kMouthRpy, kMouthRotation})
    if (seen[f] && !seen[kMouthXyz])
      return fail(path, seen[f], std::string(kFields[f].name) + " given without mouth.xyz");

  UserProfile p;
  if (seen[kMouthXyz]) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Map<const Eigen::Vector3d>(value[kMouthXyz].data());
    if (seen[kMouthRpy]) T.linear() = rotationFromRpy(Eigen::Vector3d(value[kMouthRpy][0], value[kMouthRpy][1], value[kMouthRpy][2]));
    if (seen[kMouthRotation])
      T.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(value[kMouthRotation].data());
    p.mouth = T;
  }
  if (seen[kPlateCentre]) p.plate_centre = Eigen::Map<const Eigen::Vector3d>(value[kPlateCentre].data());
  if (seen[kPlateRadius]) p.plate_radius = value[kPlateRadius][0];
  return p;
}

Result<std::string> formatProfile(const UserProfile& profile, const std::string& path) {
  std::string text = "# feedsim user profile (world frame, metres, radians)\n";
  if (profile.mouth) {
    const Eigen::Vector3d xyz = profile.mouth->translation();
    const Eigen::Matrix3d R = profile.mouth->linear();
    if (!xyz.allFinite()) return fail(path, "cannot save profile: mouth.xyz is not finite");
    if (!isRotation(R)) return fail(path, "cannot save profile: the mouth rotation is not a rotation matrix");
    const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> rows = R;
    const Eigen::Vector3d rpy = rpyFromRotation(R);  // for the human-readable comment only
    text += "mouth.xyz = " + numbers(xyz.data(), 3) + "\n";
    text += "# mouth orientation as roll pitch yaw (rad): " + numbers(rpy.data(), 3) + "\n";
    text += "mouth.rotation = " + numbers(rows.data(), 9) + "\n";
  }
  if (profile.plate_centre) {
    if (!profile.plate_centre->allFinite()) return fail(path, "cannot save profile: plate.centre is not finite");
    text += "plate.centre = " + numbers(profile.plate_centre->data(), 3) + "\n";
  }
  if (profile.plate_radius) {
    const double r = *profile.plate_radius;
    if (!(r > 0.0) || !std::isfinite(r))
      return fail(path, "cannot save profile: plate.radius must be > 0 (got " + shortestNumber(r) + ")");
    text += "plate.radius = " + shortestNumber(r) + "\n";
  }

  return text;
}

Status saveProfile(const std::string& path, const UserProfile& profile) {
  auto formatted = formatProfile(profile, path);
  if (!formatted) return formatted.error();
  if (Status s = writeFileAtomically(path, formatted.value(), "profile"); !s.ok()) return fail(path, "cannot write profile");
  return {};
}

}  // namespace feedsim
