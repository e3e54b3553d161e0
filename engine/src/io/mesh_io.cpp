// Mesh URIs and mesh files (assimp). The only file that includes assimp.
#include "feedsim/mesh_io.hpp"

#include <algorithm>
#include <cmath>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <cstdlib>
#include <fstream>
#include <filesystem>
#include <mutex>
#include <sstream>

#include <malloc.h>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/config.h>

#include "io/child_call.hpp"

namespace fs = std::filesystem;

namespace feedsim {
namespace {

// Folders named `name` below `dir` (ROS finds packages anywhere under a package path), depth
// first in sorted order so the result does not depend on the file system; at most `depth` deep.
void findPackageDirs(const fs::path& dir, const std::string& name, int depth, std::vector<fs::path>& out) {
  if (depth <= 0) return;
  std::error_code ec;
  std::vector<fs::path> subdirs;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_directory(ec) && !it->is_symlink(ec)) subdirs.push_back(it->path());
  std::sort(subdirs.begin(), subdirs.end());
  for (const auto& d : subdirs) {
    if (d.filename() == name) out.push_back(d);
    else findPackageDirs(d, name, depth - 1, out);
  }
}

bool isFile(const std::string& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

std::vector<std::string> splitColon(const char* s) {
  std::vector<std::string> out;
  if (!s) return out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ':'))
    if (!item.empty()) out.push_back(item);
  return out;
}

void collect(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, bool separate,
             std::vector<geom::TriMesh>& out) {
  const aiMatrix4x4 T = parent * node->mTransformation;
  for (unsigned k = 0; k < node->mNumMeshes; ++k) {
    const aiMesh* m = scene->mMeshes[node->mMeshes[k]];
    if (separate || out.empty()) {
      out.emplace_back();
      out.back().name = m->mName.length ? m->mName.C_Str() : node->mName.C_Str();
    }
    geom::TriMesh& dst = out.back();
    const int base = static_cast<int>(dst.vertices.size());
    for (unsigned v = 0; v < m->mNumVertices; ++v) {
      const aiVector3D p = T * m->mVertices[v];
      dst.vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      const aiFace& face = m->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      dst.triangles.push_back({base + static_cast<int>(face.mIndices[0]),
                               base + static_cast<int>(face.mIndices[1]),
                               base + static_cast<int>(face.mIndices[2])});
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) collect(scene, node->mChildren[c], T, separate, out);
}

// What assimp's post-processing takes for granted: faces index existing vertices, which are finite.
Status checkRaw(const aiScene& scene, const std::string& path) {
  for (unsigned k = 0; k < scene.mNumMeshes; ++k) {
    const aiMesh& m = *scene.mMeshes[k];
    for (unsigned v = 0; v < m.mNumVertices; ++v)
      if (!std::isfinite(m.mVertices[v].x) || !std::isfinite(m.mVertices[v].y) || !std::isfinite(m.mVertices[v].z))
        return fail(path, "vertex " + std::to_string(v) + " is not finite");
    for (unsigned f = 0; f < m.mNumFaces; ++f)
      for (unsigned i = 0; i < m.mFaces[f].mNumIndices; ++i)
        if (m.mFaces[f].mIndices[i] >= m.mNumVertices)
          return fail(path, "face " + std::to_string(f) + " uses vertex " + std::to_string(m.mFaces[f].mIndices[i]) +
                                " of " + std::to_string(m.mNumVertices));
  }
  return {};
}

// assimp's triangulation asserts (aborts) when a mesh says it has polygons and has none. The
// case found (a PLY face of no vertices, flagged as a polygon) is refused by assimp's validation
// before this; validation does not check the converse (a type flagged with no face of it), so
// each mesh's primitive types are set from its faces before any post-processing step reads them.
void markPrimitiveTypes(const aiScene& scene) {
  for (unsigned k = 0; k < scene.mNumMeshes; ++k) {
    aiMesh& m = *scene.mMeshes[k];  // the importer owns it; its meshes are writable through the scene
    unsigned types = 0;
    for (unsigned f = 0; f < m.mNumFaces; ++f) {
      const unsigned n = m.mFaces[f].mNumIndices;
      types |= n == 1 ? aiPrimitiveType_POINT : n == 2 ? aiPrimitiveType_LINE : n == 3 ? aiPrimitiveType_TRIANGLE
                                                                                      : aiPrimitiveType_POLYGON;
    }
    m.mPrimitiveTypes = types;
  }
}

// assimp's OFF reader clamps a face index past the last vertex to the last vertex: an OFF file's
// faces are checked in its text first (header "OFF", counts, vertex lines, then "K i1 .. iK").
Status checkOffIndices(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    line = line.substr(0, line.find('#'));
    if (line.find_first_not_of(" \t\r") != std::string::npos) lines.push_back(line);
  }
  if (lines.empty() || lines[0].find("OFF") == std::string::npos) return {};  // assimp says what is wrong
  std::istringstream counts(lines[0].substr(lines[0].find("OFF") + 3) + " " + (lines.size() > 1 ? lines[1] : ""));
  long nv = -1, nf = -1;
  counts >> nv >> nf;
  const std::size_t first_face = lines[0].find_first_of("0123456789") != std::string::npos ? 1 : 2;
  if (nv < 0 || nf < 0) return {};
  for (long f = 0; f < nf && first_face + static_cast<std::size_t>(nv + f) < lines.size(); ++f) {
    std::istringstream face(lines[first_face + static_cast<std::size_t>(nv + f)]);
    long k = 0, index = 0;
    face >> k;
    for (long i = 0; i < k && face >> index; ++i)
      if (index < 0 || index >= nv)
        return fail(path, "face " + std::to_string(f) + " uses vertex " + std::to_string(index) + " of " + std::to_string(nv));
  }
  return {};
}

bool isPlyType(const std::string& t) {
  static const char* const kTypes[] = {"char",  "uchar", "short",  "ushort", "int",    "uint",   "float",   "double",
                                       "int8",  "uint8", "int16",  "uint16", "int32",  "uint32", "float32", "float64"};
  return std::find_if(std::begin(kTypes), std::end(kTypes), [&](const char* k) { return t == k; }) != std::end(kTypes);
}

// Why one PLY header line (after the first) is not PLY, or "" when it is: format, comment,
// obj_info, element NAME COUNT, property TYPE NAME, property list COUNT_TYPE ITEM_TYPE NAME.
std::string plyHeaderLineError(const std::string& line) {
  for (unsigned char c : line)
    if (c < 0x20 || c > 0x7e) return "a byte that is not printable ASCII";
  std::istringstream in(line);
  std::vector<std::string> w;
  for (std::string word; in >> word;) w.push_back(word);
  if (w.empty()) return "an empty line";
  if (w[0] == "comment" || w[0] == "obj_info") return "";
  if (w[0] == "format") {
    const bool known = w.size() == 3 && (w[1] == "ascii" || w[1] == "binary_little_endian" || w[1] == "binary_big_endian");
    return known ? "" : "not 'format ascii|binary_little_endian|binary_big_endian VERSION'";
  }
  if (w[0] == "element") {
    const bool counted = w.size() == 3 && !w[2].empty() && w[2].size() <= 10 &&
                         std::all_of(w[2].begin(), w[2].end(), [](unsigned char c) { return std::isdigit(c) != 0; });
    return counted ? "" : "not 'element NAME COUNT'";
  }
  if (w[0] == "property") {
    if (w.size() == 3 && isPlyType(w[1])) return "";
    if (w.size() == 5 && w[1] == "list" && isPlyType(w[2]) && isPlyType(w[3])) return "";
    return "not 'property TYPE NAME' or 'property list COUNT_TYPE ITEM_TYPE NAME' with a PLY type";
  }
  return "'" + w[0] + "' is not a PLY header keyword";
}

// assimp's PLY reader does not return from some malformed headers (no end_header line; a
// property line of stray bytes): the header is checked first, line by line, within its first
// 64 KiB — the magic "ply", the keywords of the format, then "end_header".
Status checkPlyHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(64 * 1024, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  if (head.rfind("ply", 0) != 0) return fail(path, "not a PLY file (no 'ply' on its first line)");
  const std::size_t end = head.find("\nend_header");
  if (end == std::string::npos) return fail(path, "PLY header without 'end_header' (in its first 64 KiB)");
  std::istringstream lines(head.substr(0, end));
  std::string line;
  std::getline(lines, line);  // "ply"
  for (int n = 2; std::getline(lines, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string why = plyHeaderLineError(line);
    if (!why.empty()) return fail(path + ":" + std::to_string(n), "PLY header line not understood: " + why);
  }
  return {};
}

// assimp's OBJ reader allocates and zeroes a 16 MB read buffer for every file, whatever its size
// (IOStreamBuffer). From glibc's default mmap threshold up, each one is fresh pages from the
// kernel, ~100 ms of page faults on this machine (docs/performance.md §5). Served from the heap
// instead, and the heap not trimmed back after each, the buffer's pages are faulted in once and
// reused by every later file. Process-wide; set once, before the first import.
void keepReadBuffersInTheHeap() {
  static std::once_flag once;
  std::call_once(once, [] {
    mallopt(M_MMAP_THRESHOLD, 32 << 20);  // bytes: glibc's largest allowed value on 64-bit
    mallopt(M_TRIM_THRESHOLD, 64 << 20);
  });
}

// The meshes as the bytes of the importing child's result: per mesh its name, its vertices
// (x, y, z doubles) and its triangles (3 ints), each list after its count; the native layout,
// as both ends are the same executable.
template <typename T>
void put(std::string& out, const T* v, size_t n) {
  out.append(reinterpret_cast<const char*>(v), n * sizeof(T));
}

std::string encode(const std::vector<geom::TriMesh>& meshes) {
  std::string out;
  const uint64_t count = meshes.size();
  put(out, &count, 1);
  for (const auto& m : meshes) {
    const uint64_t sizes[3] = {m.name.size(), m.vertices.size(), m.triangles.size()};
    put(out, sizes, 3);
    put(out, m.name.data(), m.name.size());
    for (const auto& v : m.vertices) put(out, v.data(), 3);
    for (const auto& t : m.triangles) put(out, t.data(), 3);
  }
  return out;
}

// encode's inverse; an Error naming `path` when the bytes are not a whole result.
Result<std::vector<geom::TriMesh>> decode(const std::string& bytes, const std::string& path) {
  size_t at = 0;
  auto take = [&](void* dst, size_t n) {
    if (n > bytes.size() - at) return false;
    std::memcpy(dst, bytes.data() + at, n);
    at += n;
    return true;
  };
  const Error broken = fail(path, "the mesh importer's result is incomplete");
  uint64_t count = 0;
  if (!take(&count, sizeof count) || count > bytes.size()) return broken;
  std::vector<geom::TriMesh> out(count);
  for (auto& m : out) {
    uint64_t sizes[3];
    if (!take(sizes, sizeof sizes) || sizes[0] > bytes.size() || sizes[1] > bytes.size() || sizes[2] > bytes.size())
      return broken;
    m.name.resize(sizes[0]);
    m.vertices.resize(sizes[1]);
    m.triangles.resize(sizes[2]);
    if (!take(m.name.data(), sizes[0])) return broken;
    for (auto& v : m.vertices)
      if (!take(v.data(), 3 * sizeof(double))) return broken;
    for (auto& t : m.triangles)
      if (!take(t.data(), 3 * sizeof(int))) return broken;
  }
  if (at != bytes.size()) return broken;
  return out;
}

// assimp's reading, checking and post-processing of the file at `file`, in this process;
// errors name it as `path`.
Result<std::vector<geom::TriMesh>> import(const std::string& file, const std::string& path, bool separate) {
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                         aiProcess_SortByPType | aiProcess_FindDegenerates;
  // Read bare, checked, then post-processed: assimp's steps trust the indices they are given.
  const aiScene* scene = importer.ReadFile(file, 0);
  if (!scene || !scene->mRootNode)
    return fail(path, std::string("unsupported or unreadable mesh: ") + importer.GetErrorString());
  if (Status s = checkRaw(*scene, path); !s.ok()) return s.error();
  scene = importer.ApplyPostProcessing(aiProcess_ValidateDataStructure);
  if (!scene || !scene->mRootNode)
    return fail(path, std::string("malformed mesh: ") + importer.GetErrorString());
  markPrimitiveTypes(*scene);
  scene = importer.ApplyPostProcessing(flags);
  if (!scene || !scene->mRootNode)
    return fail(path, std::string("unsupported or unreadable mesh: ") + importer.GetErrorString());
  std::vector<geom::TriMesh> out;
  collect(scene, scene->mRootNode, aiMatrix4x4(), separate, out);
  return out;
}

// How long an import may take (s, wall clock): 5 s and 20 s per MiB of the file, rounded down to
// 0.1 s. Kinova's COLLADA meshes (≤ 3 MiB) import in under 0.5 s; assimp's readers do not return
// from some malformed files (timeouts open upstream for its OBJ, COLLADA and OFF readers),
// whatever checks come first.
double importDeadline(const std::string& path) {
  std::error_code ec;
  const auto bytes = fs::file_size(path, ec);
  return std::floor(10.0 * (5.0 + 20.0 * (ec ? 0.0 : static_cast<double>(bytes) / (1 << 20)))) / 10.0;
}

Result<std::vector<geom::TriMesh>> load(const std::string& path, bool separate) {
  if (!isFile(path)) return fail(path, "mesh file not found");
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".off")
    if (Status s = checkOffIndices(path); !s.ok()) return s.error();
  if (ext == ".ply")
    if (Status s = checkPlyHeader(path); !s.ok()) return s.error();
  // Imported in a worker process under a deadline: a file assimp hangs or crashes on is an Error.
  // The worker is forked on the first import and serves the process's later ones (its pages,
  // e.g. assimp's 16 MB OBJ read buffer, stay faulted in; keepReadBuffersInTheHeap).
  keepReadBuffersInTheHeap();  // before the fork: the worker has it too
  // A request: 'S' (regions kept separate) or 'W' (whole), the file's absolute path, '\0', the
  // path as given (for the messages).
  static io::ChildWorker* const importer = new io::ChildWorker([](const std::string& request) -> Result<std::string> {
    const size_t nul = request.find('\0');
    if (request.size() < 2 || nul == std::string::npos) return Error{"mesh import: a malformed request"};
    auto r = import(request.substr(1, nul - 1), request.substr(nul + 1), request[0] == 'S');
    if (!r) return r.error();
    return encode(r.value());
  });  // never freed: the worker ends when this process does (its socket closes)
  const std::string request = (separate ? "S" : "W") + fs::absolute(path).string() + '\0' + path;
  auto bytes = importer->call(request, importDeadline(path), path + ": mesh import");
  if (!bytes) return bytes.error();
  auto out = decode(bytes.value(), path);
  if (!out) return out.error();
  size_t tris = 0;
  for (const auto& m : out.value()) tris += m.triangles.size();
  if (tris == 0) return fail(path, "mesh has no triangles");
  return out;
}

}  // namespace

std::vector<std::string> rosPackagePath() { return splitColon(std::getenv("ROS_PACKAGE_PATH")); }

Result<ResolvedUri> resolveMeshUri(const std::string& uri, const std::string& base_dir,
                                   const PackagePaths& paths) {
  ResolvedUri r;
  auto tryPath = [&r](const std::string& p) {
    r.tried.push_back(p);
    if (r.path.empty() && isFile(p)) r.path = p;
  };
  const std::string pkg = "package://", file = "file://";
  if (uri.rfind(pkg, 0) == 0) {
    const std::string rest = uri.substr(pkg.size());
    const size_t slash = rest.find('/');
    if (slash == std::string::npos || slash == 0)
      return Error{"mesh URI '" + uri + "': expected package://NAME/path"};
    const std::string name = rest.substr(0, slash), rel = rest.substr(slash + 1);
    std::vector<std::string> dirs = paths.dirs;
    if (paths.use_ros_package_path)
      for (const auto& d : rosPackagePath()) dirs.push_back(d);
    for (const auto& d : dirs) {
      fs::path dir = fs::path(d).lexically_normal();
      if (dir.filename().empty()) dir = dir.parent_path();  // "pkg/" -> "pkg"
      if (dir.filename() == name) tryPath((dir / rel).string());
      tryPath((dir / name / rel).string());
    }
    // Not found directly: look for the package deeper below each folder, as ROS does.
    for (const auto& d : dirs) {
      if (!r.path.empty()) break;
      std::vector<fs::path> found;
      findPackageDirs(fs::path(d), name, 4, found);
      for (const auto& p : found) tryPath((p / rel).string());
    }
    if (dirs.empty()) r.tried.push_back("(no package folders: give --package-path DIR or set ROS_PACKAGE_PATH)");
    return r;
  }
  if (uri.rfind(file, 0) == 0) {
    const std::string p = uri.substr(file.size());
    tryPath(fs::path(p).is_absolute() ? p : (fs::path(base_dir) / p).string());
    return r;
  }
  const size_t scheme = uri.find("://");
  if (scheme != std::string::npos)
    return Error{"mesh URI '" + uri + "': unsupported scheme '" + uri.substr(0, scheme) +
                 "://' (use a path, file:// or package://)"};
  tryPath(fs::path(uri).is_absolute() ? uri : (fs::path(base_dir) / uri).string());
  return r;
}

Result<geom::TriMesh> loadMeshFile(const std::string& path) {
  auto r = load(path, false);
  if (!r) return r.error();
  return std::move(r.value().front());
}

Result<std::vector<geom::TriMesh>> loadMeshRegions(const std::string& path) { return load(path, true); }

}  // namespace feedsim
