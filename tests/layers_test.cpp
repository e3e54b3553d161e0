// The layers of engine/layers.txt hold (docs/architecture.md §1): every #include in engine/, src/,
// bench/ and tools/ names a header of the file's own layer, of a layer it uses (transitively; an
// engine layer's private headers only where it declares them open), the C++ standard library, or a
// third-party library allowed in that file; every public header shares its name with a source.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path kRoot = FEEDSIM_SOURCE_DIR;

struct Allowed {
  std::string library;
  std::vector<std::string> paths;  // files or folders it is limited to; empty: the whole layer
};

struct Layer {
  std::string name;
  int line = 0;
  std::vector<std::string> folders, uses, open, headers;
  std::vector<Allowed> third_party;
  bool engine = false;  // under engine/src: its private headers are closed unless open
};

struct Rules {
  std::map<std::string, std::vector<std::string>> libraries;  // name -> include patterns
  std::vector<Layer> layers;
  std::vector<std::string> errors;  // "layers.txt:N: ..."
};

std::vector<std::string> splitList(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, sep);)
    if (!item.empty()) out.push_back(item);
  return out;
}

bool startsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

Rules readRules(const fs::path& file) {
  Rules r;
  std::ifstream in(file);
  if (!in) {
    r.errors.push_back(file.string() + ": cannot open");
    return r;
  }
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    std::vector<std::string> words = splitList(std::regex_replace(line, std::regex("\\s+"), " "), ' ');
    if (words.empty() || words[0][0] == '#') continue;
    const std::string where = "layers.txt:" + std::to_string(n) + ": ";
    if (words[0] == "library" && words.size() >= 3) {
      r.libraries[words[1]].assign(words.begin() + 2, words.end());
    } else if (words[0] == "layer" && words.size() >= 3) {
      Layer L;
      L.name = words[1];
      L.line = n;
      for (std::size_t i = 2; i < words.size(); ++i) {
        const std::size_t eq = words[i].find('=');
        const std::string key = words[i].substr(0, eq), value = eq == std::string::npos ? "" : words[i].substr(eq + 1);
        if (key == "folders") L.folders = splitList(value, ',');
        else if (key == "uses") L.uses = splitList(value, ',');
        else if (key == "open") L.open = splitList(value, ',');
        else if (key == "headers") L.headers = splitList(value, ',');
        else if (key == "third_party")
          for (const std::string& item : splitList(value, ',')) {
            std::vector<std::string> parts = splitList(item, '@');
            if (parts.empty()) continue;
            L.third_party.push_back({parts[0], {parts.begin() + 1, parts.end()}});
          }
        else r.errors.push_back(where + "unknown key '" + key + "'");
      }
      if (L.folders.empty()) r.errors.push_back(where + "layer " + L.name + " has no folders");
      L.engine = !L.folders.empty() && startsWith(L.folders[0], "engine/src/");
      r.layers.push_back(L);
    } else {
      r.errors.push_back(where + "neither a 'library' nor a 'layer' line");
    }
  }
  return r;
}

// What the rules say about the tree: each file's layer, each public header's layer, the closure
// of `uses`; then the check of one file's text.
class Checker {
 public:
  explicit Checker(Rules rules) : rules_(std::move(rules)) {
    for (std::size_t i = 0; i < rules_.layers.size(); ++i) index_[rules_.layers[i].name] = static_cast<int>(i);
    for (std::size_t i = 0; i < rules_.layers.size(); ++i) {
      const Layer& L = rules_.layers[i];
      const std::string where = "layers.txt:" + std::to_string(L.line) + ": layer " + L.name + ": ";
      std::set<int> below;
      for (const std::string& u : L.uses) {
        auto it = index_.find(u);
        if (it == index_.end() || it->second >= static_cast<int>(i)) {
          rules_.errors.push_back(where + "uses '" + u + "', which is not a layer declared above it");
          continue;
        }
        below.insert(it->second);
        below.insert(closure_[it->second].begin(), closure_[it->second].end());
      }
      closure_.push_back(below);
      for (const Allowed& a : L.third_party)
        if (!rules_.libraries.count(a.library)) rules_.errors.push_back(where + "unknown library '" + a.library + "'");
      for (const std::string& f : L.folders)
        if (!fs::exists(kRoot / f)) rules_.errors.push_back(where + "folder " + f + " does not exist");
    }
    // public headers: X.hpp belongs to the engine layer that holds X.cpp, or to the one that lists it
    for (const auto& e : fs::directory_iterator(kRoot / "engine/include/feedsim")) {
      const std::string h = e.path().filename().string();
      std::vector<std::string> owners;
      for (const Layer& L : rules_.layers) {
        if (std::find(L.headers.begin(), L.headers.end(), h) != L.headers.end()) owners.push_back(L.name + " (headers=)");
        if (!L.engine) continue;
        for (const std::string& f : L.folders)
          if (fs::exists(kRoot / f / (e.path().stem().string() + ".cpp"))) owners.push_back(L.name + " (" + f + "/" + e.path().stem().string() + ".cpp)");
      }
      if (owners.size() == 1) header_layer_[h] = owners[0].substr(0, owners[0].find(' '));
      else if (owners.empty())
        rules_.errors.push_back("engine/include/feedsim/" + h + ": no source of the same name in an engine layer, and no layer lists it in headers=");
      else {
        std::string all;
        for (const std::string& o : owners) all += (all.empty() ? "" : ", ") + o;
        rules_.errors.push_back("engine/include/feedsim/" + h + ": claimed by more than one layer: " + all);
      }
    }
  }

  const std::vector<std::string>& errors() const { return rules_.errors; }

  // The layer of a file (a path from the root): the layer of its longest folder; a public header's
  // is its owner's. Empty: none.
  std::string layerOf(const std::string& path) const {
    if (startsWith(path, "engine/include/feedsim/")) {
      auto it = header_layer_.find(path.substr(std::string("engine/include/feedsim/").size()));
      return it == header_layer_.end() ? "" : it->second;
    }
    std::string best;
    std::size_t best_len = 0;
    for (const Layer& L : rules_.layers)
      for (const std::string& f : L.folders)
        if ((path == f || startsWith(path, f + "/")) && f.size() > best_len) {
          best = L.name;
          best_len = f.size();
        }
    return best;
  }

  // Every broken rule in one file's text, as "path:line: what".
  std::vector<std::string> check(const std::string& path, const std::string& text) const {
    std::vector<std::string> out;
    const std::string own = layerOf(path);
    if (own.empty()) return {path + ": belongs to no layer of engine/layers.txt"};
    const Layer& L = rules_.layers[index_.at(own)];
    const bool public_header = startsWith(path, "engine/include/feedsim/");
    static const std::regex include_re(R"(^\s*#\s*include\s*([<"])([^>"]+)[>"])");
    std::istringstream in(text);
    int n = 0;
    for (std::string line; std::getline(in, line);) {
      ++n;
      std::smatch m;
      if (!std::regex_search(line, m, include_re)) continue;
      const std::string name = m[2];
      const std::string at = path + ":" + std::to_string(n) + ": #include " + std::string(m[1]) + name + (m[1] == "<" ? ">" : "\"") + ": ";
      if (m[1] == "<") {
        if (name.find('.') == std::string::npos && name.find('/') == std::string::npos) continue;  // the standard library
        const std::string lib = libraryOf(name);
        if (lib.empty()) {
          out.push_back(at + "a header of no library declared in engine/layers.txt");
          continue;
        }
        if (public_header ? lib != "eigen" : !allowedHere(L, lib, path))
          out.push_back(at + lib + " is not allowed in " + (public_header ? "a public header (only Eigen is)" : "layer " + own + " here"));
        continue;
      }
      // a quoted include: a public header, or a file of the tree
      std::string target;
      if (startsWith(name, "feedsim/")) {
        target = "engine/include/" + name;
        if (!fs::exists(kRoot / target)) {
          out.push_back(at + "no such public header");
          continue;
        }
      } else {
        if (public_header) {
          out.push_back(at + "a public header may include only public headers (feedsim/...)");
          continue;
        }
        const fs::path dir = fs::path(path).parent_path();
        for (const fs::path& base : {dir, fs::path("engine/src"), fs::path("src"), fs::path("bench"), fs::path("tools")})
          if (fs::exists(kRoot / base / name)) {
            target = (base / name).lexically_normal().string();
            break;
          }
        if (target.empty()) {
          out.push_back(at + "no such file in the tree");
          continue;
        }
      }
      const std::string to = layerOf(target);
      if (to == own) continue;
      if (to.empty()) {
        out.push_back(at + target + " belongs to no layer");
        continue;
      }
      const int ti = index_.at(to);
      if (!closure_[index_.at(own)].count(ti)) {
        out.push_back(at + target + " is in layer " + to + ", which layer " + own + " does not use");
        continue;
      }
      const Layer& T = rules_.layers[ti];
      const bool private_header = T.engine && !startsWith(target, "engine/include/");
      const std::string file = fs::path(target).filename().string();
      if (private_header && std::find(T.open.begin(), T.open.end(), "*") == T.open.end() &&
          std::find(T.open.begin(), T.open.end(), file) == T.open.end())
        out.push_back(at + "a private header of layer " + to + " that it does not open to the layers above");
    }
    return out;
  }

 private:
  std::string libraryOf(const std::string& name) const {
    for (const auto& [lib, patterns] : rules_.libraries)
      for (const std::string& p : patterns) {
        const bool prefix = !p.empty() && (p.back() == '/' || p.back() == '_');
        if (prefix ? startsWith(name, p) : name == p) return lib;
      }
    return "";
  }

  static bool allowedHere(const Layer& L, const std::string& lib, const std::string& path) {
    for (const Allowed& a : L.third_party) {
      if (a.library != lib) continue;
      if (a.paths.empty()) return true;
      for (const std::string& p : a.paths)
        if (path == p || startsWith(path, p.back() == '/' ? p : p + "/")) return true;
    }
    return false;
  }

  Rules rules_;
  std::map<std::string, int> index_;
  std::vector<std::set<int>> closure_;
  std::map<std::string, std::string> header_layer_;
};

const Checker& checker() {
  static const Checker c(readRules(kRoot / "engine/layers.txt"));
  return c;
}

std::vector<std::string> sourceFiles() {
  std::vector<std::string> files;
  for (const char* top : {"engine", "src", "bench", "tools"})
    for (const auto& e : fs::recursive_directory_iterator(kRoot / top)) {
      const std::string ext = e.path().extension().string();
      if (e.is_regular_file() && (ext == ".cpp" || ext == ".hpp" || ext == ".h"))
        files.push_back(fs::relative(e.path(), kRoot).generic_string());
    }
  std::sort(files.begin(), files.end());
  return files;
}

std::string join(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

TEST(Layers, TheDeclarationIsWellFormedAndEveryPublicHeaderHasOneLayer) {
  EXPECT_TRUE(checker().errors().empty()) << join(checker().errors());
}

TEST(Layers, EveryIncludeOfTheTreeFollowsTheRules) {
  std::vector<std::string> broken;
  const std::vector<std::string> files = sourceFiles();
  ASSERT_GT(files.size(), 150u);
  for (const std::string& f : files) {
    std::ifstream in(kRoot / f);
    std::stringstream text;
    text << in.rdbuf();
    for (const std::string& b : checker().check(f, text.str())) broken.push_back(b);
  }
  EXPECT_TRUE(broken.empty()) << broken.size() << " broken rule(s):\n" << join(broken);
}

// The checker itself: each kind of break, in a file it is shown as if it were in the tree.
TEST(Layers, TheCheckFindsEachKindOfBrokenRule) {
  const Checker& c = checker();
  auto one = [&](const std::string& path, const std::string& text, const std::string& expected) {
    const std::vector<std::string> found = c.check(path, text);
    ASSERT_EQ(found.size(), 1u) << path << ": " << join(found);
    EXPECT_NE(found[0].find(expected), std::string::npos) << found[0];
  };
  one("engine/src/core/x.cpp", "#include \"feedsim/session.hpp\"\n", "is in layer session, which layer core does not use");
  one("engine/src/motion/x.cpp", "#include <vector>\n#include <lua.hpp>\n", "lua is not allowed in layer motion");
  one("engine/src/motion/x.cpp", "#include \"physics/shapes.hpp\"\n", "a private header of layer physics");
  one("engine/src/io/x.cpp", "#include <assimp/scene.h>\n", "assimp is not allowed in layer io here");
  one("engine/src/physics/x.cpp", "#include <SDL2/SDL.h>\n", "a header of no library");
  one("engine/include/feedsim/geom.hpp", "#include <btBulletCollisionCommon.h>\n", "not allowed in a public header");
  one("engine/include/feedsim/geom.hpp", "#include \"core/text.hpp\"\n", "may include only public headers");
  one("src/cli/x.cpp", "#include \"physics/shapes.hpp\"\n", "a private header of layer physics");
  one("engine/src/nowhere.cpp", "", "belongs to no layer");
  // and what is allowed: the own layer, a layer below with its open headers, the standard library
  EXPECT_TRUE(c.check("engine/src/scene/x.cpp", "#include \"lua/lua_state.hpp\"\n#include \"feedsim/physics.hpp\"\n#include <map>\n").empty());
  EXPECT_TRUE(c.check("engine/src/io/mesh_io.cpp", "#include <assimp/scene.h>\n#include \"io/xml_scan.hpp\"\n").empty());
  EXPECT_TRUE(c.check("engine/src/session/x.cpp", "#include \"core/text.hpp\"\n#include \"scene/scene_setting_lua.hpp\"\n").empty());
}

}  // namespace
