#include "feedsim/trace.hpp"

#include "feedsim/number_text.hpp"

namespace feedsim {

std::string traceHeader(int nq, const std::vector<std::string>& extra) {
  std::string header = "t,state";
  for (int i = 1; i <= nq; ++i) header += ",q" + std::to_string(i);
  header += ",tip_x,tip_y,tip_z,tip_qx,tip_qy,tip_qz,tip_qw,tool,fx,fy,fz,tx,ty,tz";
  for (const auto& e : extra) header += "," + e;
  return header + "\n";
}

std::string traceLine(const TraceRow& row, const std::vector<std::string>& extra) {
  std::string line;
  line.reserve(512);
  auto number = [&line](double v) {
    line += ',';
    appendNumber(line, v);
  };
  appendNumber(line, row.t);
  line += ',';
  line += row.state;
  for (int i = 0; i < row.q.size(); ++i) number(row.q[i]);
  const Eigen::Vector3d p = row.tip.translation();
  Eigen::Quaterniond q(row.tip.linear());
  q.normalize();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  for (double v : {p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w()}) number(v);
  line += ',';
  line += row.tool;
  for (const Eigen::Vector3d& v : {row.wrench.force, row.wrench.torque})
    for (int i = 0; i < 3; ++i) number(v[i]);
  for (const auto& e : extra) {
    line += ',';
    line += e;
  }
  line += '\n';
  return line;
}

}  // namespace feedsim
