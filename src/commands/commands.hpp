// The feedsim subcommands. Each takes the full argv and the index of its first own argument and
// returns the process exit code: 0 success, 1 failure (bad input, load error), 2 usage error.
#pragma once

namespace feedsim::cli {

int cmdCheck(int argc, const char* const* argv, int first);
int cmdFk(int argc, const char* const* argv, int first);
int cmdDemo(int argc, const char* const* argv, int first);
int cmdPlot(int argc, const char* const* argv, int first);
// feedsim plot sweep (plot_sweep.cpp), reached through cmdPlot.
int cmdPlotSweep(int argc, const char* const* argv, int first);
// feedsim plot bites, food, forces, joints, table1 (plot_KIND.cpp, docs/plots.md), reached through cmdPlot.
int cmdPlotBites(int argc, const char* const* argv, int first);
int cmdPlotFood(int argc, const char* const* argv, int first);
int cmdPlotForces(int argc, const char* const* argv, int first);
int cmdPlotJoints(int argc, const char* const* argv, int first);
int cmdPlotTable1(int argc, const char* const* argv, int first);
int cmdPlotHeadings(int argc, const char* const* argv, int first);
int cmdMotion(int argc, const char* const* argv, int first);
int cmdRun(int argc, const char* const* argv, int first);
int cmdReplay(int argc, const char* const* argv, int first);
// src/viewer/view_command.cpp, or src/viewer/view_unavailable.cpp in a build without the viewer.
int cmdView(int argc, const char* const* argv, int first);
int cmdBench(int argc, const char* const* argv, int first);
int cmdSweep(int argc, const char* const* argv, int first);
int cmdFields(int argc, const char* const* argv, int first);
int cmdExperiment(int argc, const char* const* argv, int first);

}  // namespace feedsim::cli
