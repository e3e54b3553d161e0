// The trace CSV written by `feedsim motion` (and by every later command that runs the arm): a
// header row, then one row per control tick:
//   t,state,q1..qN,tip_x,tip_y,tip_z,tip_qx,tip_qy,tip_qz,tip_qw,tool,fx,fy,fz,tx,ty,tz[,extra columns]
// tip_* is the active utensil tip pose in the world (m, unit quaternion with w >= 0, world z up);
// f* and t* the wrist sensor's wrench over the tick (N, N m; TraceRow::wrench).
// Numbers are written as the shortest text that reads back to the same double, so traces are
// bit-for-bit reproducible and hashable. A run records its trace with TraceRecorder
// (trace_recorder.hpp).
#pragma once

#include <string>
#include <vector>

#include "feedsim/controller.hpp"
#include "feedsim/number_text.hpp"

namespace feedsim {

// The header line for `nq` joints plus `extra` column names, with its newline.
std::string traceHeader(int nq, const std::vector<std::string>& extra = {});
// One row as a CSV line with its newline; `extra` values follow the standard columns.
std::string traceLine(const TraceRow& row, const std::vector<std::string>& extra = {});

}  // namespace feedsim
