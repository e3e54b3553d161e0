// Sweep specs (docs/sweeps.md): a Lua data file naming one scenario, its seeds, and the scene
// fields (the `--set` names) to vary over a grid and over a seeded uniform random sample;
// expanded into configurations, the same ones in the same order for the same spec.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "feedsim/error.hpp"
#include "feedsim/scene.hpp"

namespace feedsim::cli {

// One random field: uniform in [lo, hi] (numbers or number lists of one length), or one of `values`.
struct RandomField {
  std::string field;
  std::vector<double> lo, hi;                // per component; a number is a list of one, `scalar`
  bool scalar = false;
  std::vector<SceneSetting::Value> values;   // a choice instead of a range (lo, hi empty)
};

struct SweepSpec {
  std::string file;                          // the spec file
  std::string scenario;                      // resolved path of the scenario
  std::string scene;                         // --scene for every run ("" = the scenario's own)
  std::vector<std::uint64_t> seeds;          // each configuration runs at every seed
  std::vector<SceneSetting> fixed;           // `set`: the same for every run
  std::vector<std::pair<std::string, std::vector<SceneSetting::Value>>> grid;  // by field, sorted
  int random_n = 0;                          // random draws per grid point (0 = none)
  std::uint64_t random_seed = 1;
  std::vector<RandomField> random;           // sorted by field
  bool allow_io = false;                     // --allow-io: its files anywhere, its runs trusted
};

// One configuration: the fields that vary (grid fields, then random ones, each sorted by name).
struct SweepConfig {
  std::string id;                            // 12 hex digits of the SHA-256 of its settings
  std::vector<SceneSetting> fields;
};

// Reads and checks a spec; errors name the file and the key: "s.lua: grid.plate.x: expected a
// non-empty list of values", "s.lua: unknown key 'gird'". Without allow_io (a spec we did not
// write) its scenario and scene stay in the spec's folder or the data folder, and the files its
// settings name (arm.urdf, plate.mesh, head.mesh, arm.package_paths, user.profile) are relative
// paths without '..': "s.lua: scenario '/x.lua': must be a relative path without '..' (...)".
Result<SweepSpec> loadSweepSpec(const std::string& path, bool allow_io = false);

// The configurations: the grid's Cartesian product (the last field, by name, varying fastest);
// with a random sample, random.n configurations per grid point, each with a fresh draw of every
// random field (in field order, each component from one std::mt19937_64 stream seeded with
// random_seed, whose output the standard fixes; rounded to 1e-6); one empty configuration when
// neither is given.
std::vector<SweepConfig> expandSweep(const SweepSpec& spec);

// `n` of `configs` chosen by a shuffle seeded with `seed`, in their order (all when n >= their count).
std::vector<SweepConfig> sampleSweep(const std::vector<SweepConfig>& configs, size_t n, std::uint64_t seed);

// Every setting of one configuration's runs: the fixed ones, then its fields.
std::vector<SceneSetting> runSettings(const SweepSpec& spec, const SweepConfig& config);

}  // namespace feedsim::cli
