// Overlay lines: recorded points, plans, contacts.
#include "viewer/gl/overlay.hpp"

#include <algorithm>
#include <cmath>

namespace feedsim::viewer::gl {
namespace {

void cross(Lines& l, const Eigen::Vector3d& p, double r, const Eigen::Vector3f& c) {
  for (int a = 0; a < 3; ++a) {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d[a] = r;
    l.add(p - d, p + d, c);
  }
}

void circle(Lines& l, const Eigen::Vector3d& centre, double r, const Eigen::Vector3f& c) {
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i <= 64; ++i) {
    const double a = 2 * M_PI * i / 64;
    pts.push_back(centre + Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0));
  }
  l.strip(pts, c);
}

void path(Lines& l, const motion::Path& p, const Eigen::Vector3f& c) {
  std::vector<Eigen::Vector3d> pts;
  const int n = 48;
  for (int i = 0; i <= n; ++i) pts.push_back(p.at(p.length() * i / n).T.translation());
  l.strip(pts, c);
}

}  // namespace

Eigen::Vector3f pathColour(const std::string& state) {
  if (state.find("scoop") != std::string::npos) return {0.1f, 0.75f, 0.2f};
  if (state.find("regroup") != std::string::npos || state == "arc") return {0.0f, 0.7f, 0.85f};
  return {0.95f, 0.6f, 0.0f};
}

void Overlay::build(const Session& session, bool contacts, Lines& lines) {
  // recorded points
  const SessionRecord& r = session.record();
  const Eigen::Vector3f magenta(0.85f, 0.1f, 0.75f), blue(0.1f, 0.3f, 0.95f);
  if (r.mouth) {
    cross(lines, *r.mouth, 0.015, magenta);
    circle(lines, *r.mouth, 0.01, magenta);
  }
  if (r.plate_centre) {
    cross(lines, *r.plate_centre, 0.012, blue);
    if (r.plate_radius) circle(lines, *r.plate_centre + Eigen::Vector3d(0, 0, 0.002), *r.plate_radius, blue);
  }
  // the plan: queued motions bright, the recent ones dim
  const auto& queued = session.arm().queued();
  for (const motion::Motion& m : queued) {
    const bool known = std::any_of(recent_.begin(), recent_.end(), [&](const Seen& s) { return s.path == m.path; });
    if (!known) recent_.push_back({m.path, m.state});
  }
  if (recent_.size() > 8) recent_.erase(recent_.begin(), recent_.end() - 8);
  for (const Seen& s : recent_) {
    const bool pending = std::any_of(queued.begin(), queued.end(), [&](const motion::Motion& m) { return m.path == s.path; });
    const Eigen::Vector3f c = pathColour(s.state);
    if (s.path) path(lines, *s.path, pending ? c : Eigen::Vector3f(0.55f * c + Eigen::Vector3f::Constant(0.35f)));
  }
  if (!contacts) return;
  const Eigen::Vector3f red(0.9f, 0.1f, 0.1f), yellow(0.95f, 0.85f, 0.0f);
  for (const Contact& c : session.world().contacts()) {
    cross(lines, c.point, 0.004, yellow);
    const double len = std::min(0.2, 0.01 * c.force);
    if (len > 1e-4) lines.add(c.point, c.point + c.normal * len, red);
  }
}

}  // namespace feedsim::viewer::gl
