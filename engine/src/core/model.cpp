#include "feedsim/model.hpp"

#include <algorithm>

namespace feedsim {

const char* toString(JointType t) {
  switch (t) {
    case JointType::Fixed: return "fixed";
    case JointType::Revolute: return "revolute";
    case JointType::Continuous: return "continuous";
    case JointType::Prismatic: return "prismatic";
  }
  return "?";
}

int RobotModel::linkIndex(const std::string& n) const {
  for (size_t i = 0; i < links.size(); ++i)
    if (links[i].name == n) return static_cast<int>(i);
  return -1;
}

int RobotModel::jointIndex(const std::string& n) const {
  for (size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == n) return static_cast<int>(i);
  return -1;
}

std::vector<int> RobotModel::actuatedJoints() const {
  std::vector<int> out(static_cast<size_t>(nq), -1);
  for (size_t j = 0; j < joints.size(); ++j)
    if (joints[j].q_index >= 0) out[static_cast<size_t>(joints[j].q_index)] = static_cast<int>(j);
  return out;
}

std::vector<int> RobotModel::chainJoints(int link) const {
  std::vector<int> out;
  for (int l = link; l >= 0 && links[static_cast<size_t>(l)].parent_joint >= 0;) {
    const Joint& j = joints[static_cast<size_t>(links[static_cast<size_t>(l)].parent_joint)];
    if (j.q_index >= 0) out.push_back(links[static_cast<size_t>(l)].parent_joint);
    l = j.parent_link;
  }
  std::reverse(out.begin(), out.end());
  return out;
}

double RobotModel::totalMass() const {
  double m = 0.0;
  for (const Link& l : links) m += l.inertial.mass;
  return m;
}

}  // namespace feedsim
