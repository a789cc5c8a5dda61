#include "ooe/worlds/world_files.h"

#include <tinyxml2.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <sstream>

#include "ooe/common/numbers.h"
#include "ooe/common/status.h"

namespace ooe::worlds {
namespace fs = std::filesystem;

namespace {

constexpr int kMaxIncludeDepth = 16;   // Deeper nesting is a cycle or a mistake.
constexpr int kCircleSegments = 24;    // Cylinders and spheres: 15 degree facets.
constexpr double kPlaneSlabM = 0.1;    // A <plane> becomes a slab this thick under it.
constexpr double kGroundPlaneM = 100;  // Gazebo's own ground_plane model: 100 x 100 m.

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string lowerExtension(const std::string& path) {
  return lower(fs::path(path).extension().string());
}

// Scales vertex coordinates per axis (s > 0); normals follow the inverse scale.
void scaleMesh(const Eigen::Vector3d& s, sim::TriangleMesh* mesh) {
  const Eigen::Vector3f sf = s.cast<float>();
  const Eigen::Vector3f inv = sf.cwiseInverse();
  for (auto& v : mesh->vertices) v = v.cwiseProduct(sf);
  for (auto& n : mesh->normals) {
    n = n.cwiseProduct(inv);
    const float len = n.norm();
    if (len > 0) n /= len;
  }
}

// Import options for a file with up axis z, y or auto (by its format).
sim::MeshImportOptions importFor(const std::string& path, const std::string& up_axis) {
  sim::MeshImportOptions import;
  import.up_axis = up_axis == "auto" ? autoUpAxis(path) : up_axis;
  return import;
}

// Unit primitives, CCW from outside with outward normals.
sim::TriangleMesh cylinderMesh(double radius, double length) {
  sim::TriangleMesh m;
  const int n = kCircleSegments;
  const float h = static_cast<float>(0.5 * length);
  auto ring = [&](int i) {
    const double a = 2 * M_PI * i / n;
    return Eigen::Vector3f(static_cast<float>(radius * std::cos(a)),
                           static_cast<float>(radius * std::sin(a)), 0.f);
  };
  auto add = [&](const Eigen::Vector3f& p, const Eigen::Vector3f& nrm) {
    m.vertices.push_back(p);
    m.normals.push_back(nrm);
    return static_cast<int>(m.vertices.size()) - 1;
  };
  const Eigen::Vector3f up(0, 0, 1);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3f a = ring(i), b = ring(i + 1);
    // Side: a quad with radial normals.
    const Eigen::Vector3f na = a.normalized(), nb = b.normalized();
    const int a0 = add(a - h * up, na), b0 = add(b - h * up, nb);
    const int b1 = add(b + h * up, nb), a1 = add(a + h * up, na);
    m.triangles.emplace_back(a0, b0, b1);
    m.triangles.emplace_back(a0, b1, a1);
    // Caps: fans about the axis.
    const int ct = add(h * up, up), at = add(a + h * up, up), bt = add(b + h * up, up);
    m.triangles.emplace_back(ct, at, bt);
    const int cb = add(-h * up, -up), ab = add(a - h * up, -up), bb = add(b - h * up, -up);
    m.triangles.emplace_back(cb, bb, ab);
  }
  return m;
}

sim::TriangleMesh sphereMesh(double radius) {
  sim::TriangleMesh m;
  const int n_lon = kCircleSegments, n_lat = kCircleSegments / 2;
  for (int i = 0; i <= n_lat; ++i) {
    const double theta = M_PI * i / n_lat;  // From +z down.
    for (int j = 0; j <= n_lon; ++j) {
      const double phi = 2 * M_PI * j / n_lon;
      const Eigen::Vector3f nrm(static_cast<float>(std::sin(theta) * std::cos(phi)),
                                static_cast<float>(std::sin(theta) * std::sin(phi)),
                                static_cast<float>(std::cos(theta)));
      m.vertices.push_back(static_cast<float>(radius) * nrm);
      m.normals.push_back(nrm);
    }
  }
  const int row = n_lon + 1;
  for (int i = 0; i < n_lat; ++i) {
    for (int j = 0; j < n_lon; ++j) {
      const int a = i * row + j, b = a + 1, c = a + row, d = c + 1;
      if (i > 0) m.triangles.emplace_back(a, c, b);
      if (i < n_lat - 1) m.triangles.emplace_back(b, c, d);
    }
  }
  return m;
}

// Reads one SDF file and what it includes.
class SdfReader {
 public:
  SdfReader(std::vector<std::string> model_path, SdfWorldInfo* info)
      : model_path_(std::move(model_path)), info_(info) {}

  void readFile(const std::string& path, sim::TriangleMesh* out) {
    tinyxml2::XMLDocument doc;
    const tinyxml2::XMLElement* sdf = open(path, &doc);
    const std::string dir = fs::path(path).parent_path().string();
    int placed = 0;
    for (const auto* world = sdf->FirstChildElement("world"); world;
         world = world->NextSiblingElement("world")) {
      placed += readChildren(world, Transformation::Identity(), path, dir, 0, out);
      noteSkipped(world, path);
    }
    // A model file given directly.
    placed += readChildren(sdf, Transformation::Identity(), path, dir, 0, out);
    if (placed == 0) throw InputError(path + ": no <model> or <include> in the SDF file");
  }

 private:
  [[noreturn]] static void fail(const std::string& file, const tinyxml2::XMLElement* e,
                                const std::string& msg) {
    throw InputError(file + ":" + std::to_string(e ? e->GetLineNum() : 0) + ": " + msg);
  }

  const tinyxml2::XMLElement* open(const std::string& path, tinyxml2::XMLDocument* doc) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) throw InputError(path + ": SDF file not found");
    if (doc->LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) {
      throw InputError(path + ":" + std::to_string(doc->ErrorLineNum()) +
                       ": invalid XML: " + doc->ErrorStr());
    }
    const tinyxml2::XMLElement* sdf = doc->FirstChildElement("sdf");
    if (!sdf) throw InputError(path + ": not an SDF file (no <sdf> root element)");
    return sdf;
  }

  // World elements ooe does not read that put something in the scene: said by file and line.
  void noteSkipped(const tinyxml2::XMLElement* world, const std::string& file) {
    const std::pair<const char*, const char*> kinds[] = {
        {"actor", "animated actors are not read (people to find go in objects:)"},
        {"population", "model populations are not expanded"},
        {"road", "roads are not read"},
        {"state", "a saved state is not applied (models stay at their own poses)"}};
    for (const auto& [kind, why] : kinds) {
      for (const auto* e = world->FirstChildElement(kind); e; e = e->NextSiblingElement(kind)) {
        const char* name = e->Attribute("name");
        note(file + ":" + std::to_string(e->GetLineNum()) + ": <" + kind +
             (name ? std::string(" name=\"") + name + "\"" : std::string()) + "> skipped: " + why);
      }
    }
  }

  // <model> and <include> children of `parent` (a world or a model); returns how many.
  int readChildren(const tinyxml2::XMLElement* parent, const Transformation& T_W_P,
                   const std::string& file, const std::string& dir, int depth,
                   sim::TriangleMesh* out) {
    int n = 0;
    for (const auto* m = parent->FirstChildElement("model"); m;
         m = m->NextSiblingElement("model")) {
      readModel(m, T_W_P * pose(m, file), file, dir, depth, out);
      ++n;
    }
    for (const auto* inc = parent->FirstChildElement("include"); inc;
         inc = inc->NextSiblingElement("include")) {
      readInclude(inc, T_W_P, file, dir, depth, out);
      ++n;
    }
    return n;
  }

  void readModel(const tinyxml2::XMLElement* model, const Transformation& T_W_M,
                 const std::string& file, const std::string& dir, int depth,
                 sim::TriangleMesh* out) {
    if (depth > kMaxIncludeDepth) fail(file, model, "models nest deeper than 16 (a cycle?)");
    if (info_) ++info_->models;
    for (const auto* link = model->FirstChildElement("link"); link;
         link = link->NextSiblingElement("link")) {
      const Transformation T_W_L = T_W_M * pose(link, file);
      // The camera sees visuals; a link drawn by none is given by its collision shapes.
      const char* kind = link->FirstChildElement("visual") ? "visual" : "collision";
      for (const auto* v = link->FirstChildElement(kind); v; v = v->NextSiblingElement(kind)) {
        const auto* geometry = v->FirstChildElement("geometry");
        if (!geometry) fail(file, v, std::string("<") + kind + "> without <geometry>");
        sim::TriangleMesh g = readGeometry(geometry, file, dir);
        if (g.triangles.empty()) continue;
        g.transform(T_W_L * pose(v, file));
        out->append(g);
        if (info_) ++info_->visuals;
      }
    }
    readChildren(model, T_W_M, file, dir, depth + 1, out);
  }

  void readInclude(const tinyxml2::XMLElement* inc, const Transformation& T_W_P,
                   const std::string& file, const std::string& dir, int depth,
                   sim::TriangleMesh* out) {
    const std::string uri = text(inc, "uri");
    if (uri.empty()) fail(file, inc, "<include> without <uri>");
    const std::string name = modelName(uri);
    const std::string path = resolve(uri, dir);
    if (path.empty()) {
      // Gazebo's own models, for worlds that take them from its installation.
      if (name == "ground_plane" && uri.rfind("model://", 0) == 0) {
        const Transformation T = T_W_P * pose(inc, file);
        sim::TriangleMesh g = planeMesh(Eigen::Vector3d::UnitZ(), kGroundPlaneM, kGroundPlaneM);
        g.transform(T);
        out->append(g);
        note(
            "model://ground_plane: not found along world.model_path; Gazebo's own 100 x 100 m "
            "ground plane at z = 0 stands for it");
        return;
      }
      if (name == "sun" && uri.rfind("model://", 0) == 0) {
        note("model://sun: a light, nothing to draw");
        return;
      }
      fail(file, inc, "cannot find " + uri + lookedIn(uri));
    }
    const std::string model_file = modelFile(path, file, inc);
    tinyxml2::XMLDocument doc;
    const tinyxml2::XMLElement* sdf = open(model_file, &doc);
    const auto* model = sdf->FirstChildElement("model");
    if (!model)
      throw InputError(model_file + ": no <model> in the SDF file (included by " + file + ":" +
                       std::to_string(inc->GetLineNum()) + ")");
    // The include's pose, when given, replaces the model's own (SDF <include>).
    const Transformation T_P_M =
        inc->FirstChildElement("pose") ? pose(inc, file) : pose(model, model_file);
    readModel(model, T_W_P * T_P_M, model_file, fs::path(model_file).parent_path().string(),
              depth + 1, out);
  }

  // The file an <include> names: a model folder's model.config <sdf> (its highest version),
  // else its model.sdf; or an SDF file itself.
  std::string modelFile(const std::string& path, const std::string& file,
                        const tinyxml2::XMLElement* inc) {
    std::error_code ec;
    if (fs::is_regular_file(path, ec)) return path;
    const fs::path config = fs::path(path) / "model.config";
    if (fs::is_regular_file(config, ec)) {
      tinyxml2::XMLDocument doc;
      if (doc.LoadFile(config.string().c_str()) != tinyxml2::XML_SUCCESS) {
        throw InputError(config.string() + ":" + std::to_string(doc.ErrorLineNum()) +
                         ": invalid XML: " + doc.ErrorStr());
      }
      const auto* model = doc.FirstChildElement("model");
      std::string best;
      double best_version = -1;
      for (const auto* s = model ? model->FirstChildElement("sdf") : nullptr; s;
           s = s->NextSiblingElement("sdf")) {
        double version = 0;
        const char* attr = s->Attribute("version");
        if (attr) parseNumber(attr, &version, nullptr);
        if (s->GetText() && version > best_version) {
          best_version = version;
          best = s->GetText();
        }
      }
      if (!best.empty()) {
        const fs::path f = fs::path(path) / best;
        if (!fs::is_regular_file(f, ec)) {
          throw InputError(config.string() + ": names " + best + ", which is not in " + path);
        }
        return f.string();
      }
    }
    const fs::path fallback = fs::path(path) / "model.sdf";
    if (fs::is_regular_file(fallback, ec)) return fallback.string();
    fail(file, inc, path + " has neither a model.config naming its SDF file nor a model.sdf");
  }

  sim::TriangleMesh readGeometry(const tinyxml2::XMLElement* g, const std::string& file,
                                 const std::string& dir) {
    if (const auto* e = g->FirstChildElement("box")) {
      const Eigen::Vector3d size = vector3(e, "size", file, Eigen::Vector3d::Ones());
      positive(size, e, "box <size>", file);
      sim::TriangleMesh m;
      sim::appendBox(AlignedBox{-0.5 * size, 0.5 * size}, &m);
      return m;
    }
    if (const auto* e = g->FirstChildElement("cylinder")) {
      const double r = number(e, "radius", file, 1), l = number(e, "length", file, 1);
      if (!(r > 0 && l > 0)) fail(file, e, "cylinder <radius> and <length> must be > 0");
      return cylinderMesh(r, l);
    }
    if (const auto* e = g->FirstChildElement("sphere")) {
      const double r = number(e, "radius", file, 1);
      if (!(r > 0)) fail(file, e, "sphere <radius> must be > 0");
      return sphereMesh(r);
    }
    if (const auto* e = g->FirstChildElement("plane")) {
      const Eigen::Vector3d n = vector3(e, "normal", file, Eigen::Vector3d::UnitZ());
      if (!(n.norm() > 0)) fail(file, e, "plane <normal> must not be zero");
      const Eigen::Vector2d size = vector2(e, "size", file);
      if (!(size.x() > 0 && size.y() > 0)) fail(file, e, "plane <size> must be > 0");
      return planeMesh(n.normalized(), size.x(), size.y());
    }
    if (const auto* e = g->FirstChildElement("mesh")) {
      const std::string uri = text(e, "uri");
      if (uri.empty()) fail(file, e, "<mesh> without <uri>");
      if (e->FirstChildElement("submesh")) {
        fail(file, e, "<submesh> is not supported (the whole mesh file would be drawn)");
      }
      const std::string path = resolve(uri, dir);
      std::error_code ec;
      if (path.empty() || !fs::is_regular_file(path, ec)) {
        fail(file, e, "mesh " + uri + " not found" + lookedIn(uri));
      }
      const Eigen::Vector3d scale = vector3(e, "scale", file, Eigen::Vector3d::Ones());
      positive(scale, e, "mesh <scale>", file);
      sim::TriangleMesh m;
      try {
        m = loadMeshFile(path, importFor(path, "auto"));
      } catch (const InputError& err) {
        fail(file, e, err.what());
      }
      scaleMesh(scale, &m);
      return m;
    }
    if (g->FirstChildElement("empty")) return {};
    // Geometry SDF has and ooe does not read: skipped, and said where (the world stays usable).
    for (const char* kind : {"heightmap", "polyline", "capsule", "ellipsoid"}) {
      if (const auto* e = g->FirstChildElement(kind)) {
        note(file + ":" + std::to_string(e->GetLineNum()) + ": geometry <" + kind +
             "> skipped (not read: box, cylinder, sphere, plane and mesh are); its surface is "
             "missing from the world");
        return {};
      }
    }
    const auto* e = g->FirstChildElement();
    fail(file, g,
         std::string("geometry <") + (e ? e->Name() : "") +
             "> is not supported (box, cylinder, sphere, plane and mesh are)");
  }

  static sim::TriangleMesh planeMesh(const Eigen::Vector3d& n, double sx, double sy) {
    sim::TriangleMesh m;
    sim::appendBox(AlignedBox{Eigen::Vector3d(-0.5 * sx, -0.5 * sy, -kPlaneSlabM),
                              Eigen::Vector3d(0.5 * sx, 0.5 * sy, 0)},
                   &m);
    Transformation R = Transformation::Identity();
    R.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), n).toRotationMatrix();
    m.transform(R);
    return m;
  }

  // The <pose> child of e (identity without one).
  static Transformation pose(const tinyxml2::XMLElement* e, const std::string& file) {
    const auto* p = e->FirstChildElement("pose");
    if (!p) return Transformation::Identity();
    const char* relative = p->Attribute("relative_to");
    if (!relative) relative = p->Attribute("frame");
    if (relative && *relative) {
      fail(file, p,
           std::string("<pose relative_to=\"") + relative +
               "\"> is not supported: poses are read relative to their parent element");
    }
    const char* format = p->Attribute("rotation_format");
    const bool quat = format && std::string(format) == "quat_xyzw";
    if (format && !quat && std::string(format) != "euler_rpy") {
      fail(file, p, std::string("rotation_format \"") + format + "\" is not supported");
    }
    const std::vector<double> v = numbers(p, file);
    if (v.empty()) return Transformation::Identity();
    if (v.size() != (quat ? 7u : 6u)) {
      fail(file, p,
           "<pose> must have " + std::string(quat ? "7" : "6") + " numbers, got " +
               std::to_string(v.size()));
    }
    if (quat) {
      const Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
      if (!(q.norm() > 0)) fail(file, p, "<pose> quaternion must not be zero");
      Transformation T = Transformation::Identity();
      T.linear() = q.normalized().toRotationMatrix();
      T.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
      return T;
    }
    const char* degrees = p->Attribute("degrees");
    const double k = degrees && std::string(degrees) == "true" ? M_PI / 180 : 1.0;
    return poseFromXyzRpy(v[0], v[1], v[2], k * v[3], k * v[4], k * v[5]);
  }

  static std::vector<double> numbers(const tinyxml2::XMLElement* e, const std::string& file) {
    std::vector<double> out;
    std::istringstream in(e->GetText() ? e->GetText() : "");
    std::string token;
    while (in >> token) {
      double x = 0;
      std::string why;
      if (!parseNumber(token, &x, &why)) fail(file, e, std::string("<") + e->Name() + ">: " + why);
      out.push_back(x);
    }
    return out;
  }

  static std::string text(const tinyxml2::XMLElement* e, const char* child) {
    const auto* c = e->FirstChildElement(child);
    if (!c || !c->GetText()) return {};
    std::string s = c->GetText();
    const auto b = s.find_first_not_of(" \t\r\n");
    const auto t = s.find_last_not_of(" \t\r\n");
    return b == std::string::npos ? std::string() : s.substr(b, t - b + 1);
  }

  static double number(const tinyxml2::XMLElement* e, const char* child, const std::string& file,
                       double fallback) {
    const auto* c = e->FirstChildElement(child);
    if (!c) return fallback;
    const std::vector<double> v = numbers(c, file);
    if (v.size() != 1) fail(file, c, std::string("<") + child + "> must be one number");
    return v[0];
  }

  static Eigen::Vector3d vector3(const tinyxml2::XMLElement* e, const char* child,
                                 const std::string& file, const Eigen::Vector3d& fallback) {
    const auto* c = e->FirstChildElement(child);
    if (!c) return fallback;
    const std::vector<double> v = numbers(c, file);
    if (v.size() != 3) fail(file, c, std::string("<") + child + "> must be 3 numbers");
    return {v[0], v[1], v[2]};
  }

  static Eigen::Vector2d vector2(const tinyxml2::XMLElement* e, const char* child,
                                 const std::string& file) {
    const auto* c = e->FirstChildElement(child);
    if (!c) fail(file, e, std::string("<") + child + "> is required");
    const std::vector<double> v = numbers(c, file);
    if (v.size() != 2) fail(file, c, std::string("<") + child + "> must be 2 numbers");
    return {v[0], v[1]};
  }

  static void positive(const Eigen::Vector3d& v, const tinyxml2::XMLElement* e, const char* what,
                       const std::string& file) {
    if (!(v.x() > 0 && v.y() > 0 && v.z() > 0)) fail(file, e, std::string(what) + " must be > 0");
  }

  static std::string modelName(const std::string& uri) {
    if (uri.rfind("model://", 0) != 0) return {};
    const std::string rest = uri.substr(8);
    return rest.substr(0, rest.find('/'));
  }

  // The local path a URI names ("" when not found): model:// along model_path, file://, or a
  // path relative to the naming file's folder. A relative file:// path not found there is looked
  // up as Gazebo looks up its resource paths: under each model_path folder's parent (a package's
  // root, where its models/ folder lies: the AWS RoboMaker worlds name meshes
  // file://models/<model>/meshes/...), then under each model_path folder.
  std::string resolve(const std::string& uri, const std::string& dir) {
    if (uri.rfind("model://", 0) == 0) {
      const std::string rest = uri.substr(8);
      for (const auto& d : model_path_) {
        const std::string p = existing(fs::path(d) / rest);
        if (!p.empty()) return p;
      }
      return {};
    }
    if (uri.find("://") != std::string::npos && uri.rfind("file://", 0) != 0) return {};
    const bool file_uri = uri.rfind("file://", 0) == 0;
    const std::string local = file_uri ? uri.substr(7) : uri;
    fs::path p(local);
    if (!p.is_relative()) return existing(p);
    if (std::string q = existing(fs::path(dir) / p); !q.empty()) return q;
    if (!file_uri) return {};
    for (const bool parent : {true, false})
      for (const auto& d : model_path_) {
        const fs::path root = parent ? fs::path(d).lexically_normal().parent_path() : fs::path(d);
        if (std::string q = existing(root / p); !q.empty()) return q;
      }
    return {};
  }

  // p when it exists; else the one file in p's folder whose name equals p's but for case (a world
  // made on a case-insensitive file system names aws_Spotlight_01.DAE what it ships as
  // aws_spotlight_01.DAE), with a note; else "".
  std::string existing(const fs::path& path) {
    std::error_code ec;
    const fs::path p = path.lexically_normal();
    if (fs::exists(p, ec)) return p.string();
    const fs::path folder = p.parent_path();
    if (!fs::is_directory(folder, ec)) return {};
    const std::string want = lower(p.filename().string());
    std::vector<fs::path> matches;
    for (const auto& e : fs::directory_iterator(folder, ec))
      if (lower(e.path().filename().string()) == want) matches.push_back(e.path());
    if (matches.size() != 1) return {};
    note(p.string() + ": read " + matches[0].filename().string() +
         " (the name differs in case only)");
    return matches[0].string();
  }

  std::string lookedIn(const std::string& uri) const {
    if (uri.rfind("model://", 0) == 0) {
      std::string dirs;
      for (const auto& d : model_path_) dirs += (dirs.empty() ? "" : ", ") + d;
      return " along world.model_path (" + (dirs.empty() ? std::string("empty") : dirs) + ")";
    }
    if (uri.find("://") != std::string::npos && uri.rfind("file://", 0) != 0) {
      return " (only model://, file:// and relative paths are read; download the model and add "
             "its folder to world.model_path)";
    }
    if (uri.rfind("file://", 0) == 0 && fs::path(uri.substr(7)).is_relative())
      return " (relative to the file naming it, to each world.model_path folder's parent, and to "
             "each world.model_path folder)";
    return "";
  }

  void note(const std::string& s) {
    if (info_ && std::find(info_->notes.begin(), info_->notes.end(), s) == info_->notes.end()) {
      info_->notes.push_back(s);
    }
  }

  std::vector<std::string> model_path_;
  SdfWorldInfo* info_;
};

}  // namespace

bool isValidPart(const MeshPart& part, std::string* why) {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (part.file.empty()) return fail("file: required");
  if (part.pose.size() != 6) return fail("pose: must be 6 numbers (x, y, z, roll, pitch, yaw)");
  for (double x : part.pose) {
    if (!std::isfinite(x)) return fail("pose: must be finite");
  }
  for (int a = 0; a < 3; ++a) {
    if (!(std::fabs(part.pose[a]) <= 1e4)) return fail("pose: x, y, z must be within +-10000 m");
  }
  if (part.scale.size() != 3) return fail("scale: must be 3 numbers (x, y, z)");
  for (double s : part.scale) {
    if (!(s > 0 && s <= 1e4)) return fail("scale: must be in (0, 1e4]");
  }
  if (part.up_axis != "auto" && part.up_axis != "z" && part.up_axis != "y") {
    return fail("up_axis: must be auto, z or y, got '" + part.up_axis + "'");
  }
  return true;
}

Transformation poseFromXyzRpy(double x, double y, double z, double roll, double pitch, double yaw) {
  Transformation T = Transformation::Identity();
  T.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

std::string autoUpAxis(const std::string& path) {
  const std::string ext = lowerExtension(path);
  return ext == ".dae" || ext == ".zae" || ext == ".gltf" || ext == ".glb" ? "y" : "z";
}

sim::TriangleMesh loadMeshFile(const std::string& path, const sim::MeshImportOptions& import) {
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  const bool size_known = !ec;  // A missing file: loadMesh says so; no progress line for it.
  const auto mtime = fs::last_write_time(path, ec).time_since_epoch().count();
  char opts[64];
  std::snprintf(opts, sizeof(opts), "|%s|%.17g|%llu|%lld", import.up_axis.c_str(), import.scale,
                static_cast<unsigned long long>(size), static_cast<long long>(mtime));
  const std::string key = path + opts;
  static std::mutex mutex;
  static std::map<std::string, sim::TriangleMesh> cache;
  static size_t cached_triangles = 0;
  {
    std::lock_guard<std::mutex> lock(mutex);
    const auto it = cache.find(key);
    if (it != cache.end()) return it->second;
  }
  // Progress for big files (assimp reads ~20 MB/s of OBJ): nothing else moves meanwhile.
  const bool big = size_known && size > 10'000'000;
  const auto t0 = std::chrono::steady_clock::now();
  if (big) std::fprintf(stderr, "ooe: reading mesh %s (%.0f MB)...\n", path.c_str(), size / 1e6);
  sim::TriangleMesh mesh = sim::loadMesh(path, import);
  if (big) {
    std::fprintf(stderr, "ooe: mesh %s: %zu triangles in %.1f s\n", path.c_str(),
                 mesh.triangles.size(),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::lock_guard<std::mutex> lock(mutex);
  while (!cache.empty() && cached_triangles + mesh.triangles.size() > kMeshCacheTriangles) {
    cached_triangles -= cache.begin()->second.triangles.size();
    cache.erase(cache.begin());
  }
  cached_triangles += mesh.triangles.size();
  cache[key] = mesh;
  return mesh;
}

sim::TriangleMesh loadMeshParts(const std::vector<MeshPart>& parts) {
  sim::TriangleMesh out;
  for (size_t i = 0; i < parts.size(); ++i) {
    const MeshPart& p = parts[i];
    sim::TriangleMesh m;
    try {
      m = loadMeshFile(p.file, importFor(p.file, p.up_axis));
    } catch (const InputError& e) {
      throw InputError("parts[" + std::to_string(i) + "].file: " + e.what());
    }
    scaleMesh(Eigen::Vector3d(p.scale[0], p.scale[1], p.scale[2]), &m);
    m.transform(poseFromXyzRpy(p.pose[0], p.pose[1], p.pose[2], p.pose[3], p.pose[4], p.pose[5]));
    out.append(m);
  }
  return out;
}

sim::TriangleMesh loadSdfWorld(const std::string& file, const std::vector<std::string>& model_path,
                               SdfWorldInfo* info) {
  sim::TriangleMesh out;
  SdfReader(model_path, info).readFile(file, &out);
  return out;
}

}  // namespace ooe::worlds
