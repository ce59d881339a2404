#include "vtk_writer.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <sstream>

#include "core/config.hpp"
#include "run/run_io.hpp"

namespace rm {

static_assert(std::endian::native == std::endian::little,
              "the VTK files declare byte_order=\"LittleEndian\"");

void VtkSpec::registerParams(ParamSet& p, const std::string& prefix) {
  p.flag(prefix + ".enabled", &enabled, "write VTK PolyData (vtk/*.vtp) and .pvd time series");
  p.real(prefix + ".interval", &interval, "s", "simulated time between VTK outputs", 1e-5, 1e4);
}

namespace {

// One XML PolyData piece with its arrays stored as raw appended binary: each array is a
// UInt64 byte count followed by the values, at the offset its DataArray names.
class VtpBuilder {
 public:
  enum Section { PointData, CellData, Points, Verts, Lines, Polys, kSections };

  void add(Section s, const std::string& name, const std::vector<double>& v, int components) {
    addRaw(s, name, "Float64", components, v.data(), v.size() * sizeof(double));
  }
  void add(Section s, const std::string& name, const std::vector<std::int32_t>& v, int components) {
    addRaw(s, name, "Int32", components, v.data(), v.size() * sizeof(std::int32_t));
  }
  void add(Section s, const std::string& name, const std::vector<std::int64_t>& v) {
    addRaw(s, name, "Int64", 1, v.data(), v.size() * sizeof(std::int64_t));
  }
  // Cells given as lists of point indices.
  void cells(Section s, const std::vector<std::vector<std::int64_t>>& cells) {
    std::vector<std::int64_t> connectivity, offsets;
    for (const auto& c : cells) {
      connectivity.insert(connectivity.end(), c.begin(), c.end());
      offsets.push_back(static_cast<std::int64_t>(connectivity.size()));  // end of each cell
    }
    add(s, "connectivity", connectivity);
    add(s, "offsets", offsets);
    count_[s] = static_cast<long>(cells.size());
  }
  std::string str(long points) const {
    std::ostringstream x;
    x << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\">\n  <PolyData>\n"
      << "    <Piece NumberOfPoints=\"" << points << "\" NumberOfVerts=\"" << count_[Verts]
      << "\" NumberOfLines=\"" << count_[Lines] << "\" NumberOfStrips=\"0\" NumberOfPolys=\""
      << count_[Polys] << "\">\n";
    static const char* tags[] = {"PointData", "CellData", "Points", "Verts", "Lines", "Polys"};
    for (int s = 0; s < kSections; ++s) {
      if (xml_[s].empty() && s != Points) continue;
      x << "      <" << tags[s] << ">\n" << xml_[s] << "      </" << tags[s] << ">\n";
    }
    x << "    </Piece>\n  </PolyData>\n  <AppendedData encoding=\"raw\">\n   _";
    x.write(data_.data(), static_cast<std::streamsize>(data_.size()));
    x << "\n  </AppendedData>\n</VTKFile>\n";
    return x.str();
  }

 private:
  void addRaw(Section s, const std::string& name, const char* type, int components,
              const void* bytes, std::size_t n) {
    std::ostringstream x;
    x << "        <DataArray type=\"" << type << "\" Name=\"" << name << "\" NumberOfComponents=\""
      << components << "\" format=\"appended\" offset=\"" << data_.size() << "\"/>\n";
    xml_[s] += x.str();
    const std::uint64_t header = n;
    data_.append(reinterpret_cast<const char*>(&header), sizeof header);
    data_.append(static_cast<const char*>(bytes), n);
  }
  std::string xml_[kSections];
  long count_[kSections] = {};
  std::string data_;
};

std::vector<double> flatten(const std::vector<Eigen::Vector3d>& v) {
  std::vector<double> out;
  out.reserve(3 * v.size());
  for (const auto& p : v) out.insert(out.end(), {p.x(), p.y(), p.z()});
  return out;
}

std::vector<Eigen::Vector3d> centres(const SceneSnapshot& s) {
  std::vector<Eigen::Vector3d> c;
  for (const auto& sp : s.spheres) c.push_back(sp.centre);
  return c;
}

}  // namespace

std::string spheresVtp(const SceneSnapshot& s) {
  VtpBuilder b;
  std::vector<double> radius, speed;
  std::vector<Eigen::Vector3d> velocity;
  std::vector<std::int32_t> group;
  std::vector<std::vector<std::int64_t>> verts;
  for (std::size_t i = 0; i < s.spheres.size(); ++i) {
    const SphereSnapshot& sp = s.spheres[i];
    radius.push_back(sp.radius);
    velocity.push_back(sp.velocity);
    speed.push_back(sp.velocity.norm());
    group.push_back(sp.group);
    verts.push_back({static_cast<std::int64_t>(i)});
  }
  b.add(VtpBuilder::PointData, "radius", radius, 1);
  b.add(VtpBuilder::PointData, "velocity", flatten(velocity), 3);
  b.add(VtpBuilder::PointData, "speed", speed, 1);
  b.add(VtpBuilder::PointData, s.group_name + "_id", group, 1);
  b.add(VtpBuilder::Points, "Points", flatten(centres(s)), 3);
  b.cells(VtpBuilder::Verts, verts);
  return b.str(static_cast<long>(s.spheres.size()));
}

std::string barsVtp(const SceneSnapshot& s) {
  VtpBuilder b;
  std::vector<Eigen::Vector3d> points;
  std::vector<double> radius;
  std::vector<std::vector<std::int64_t>> lines;
  for (const auto& bar : s.bars) {
    const auto k = static_cast<std::int64_t>(points.size());
    points.push_back(bar.a);
    points.push_back(bar.b);
    radius.insert(radius.end(), {bar.radius, bar.radius});
    lines.push_back({k, k + 1});
  }
  b.add(VtpBuilder::PointData, "radius", radius, 1);
  b.add(VtpBuilder::Points, "Points", flatten(points), 3);
  b.cells(VtpBuilder::Lines, lines);
  return b.str(static_cast<long>(points.size()));
}

std::string bondsVtp(const SceneSnapshot& s) {
  VtpBuilder b;
  std::vector<double> stress;
  std::vector<std::int32_t> broken;
  std::vector<std::vector<std::int64_t>> lines;
  for (const auto& bond : s.bonds) {
    stress.push_back(bond.stress);
    broken.push_back(bond.broken ? 1 : 0);
    lines.push_back({bond.a, bond.b});
  }
  b.add(VtpBuilder::CellData, "stress", stress, 1);
  b.add(VtpBuilder::CellData, "broken", broken, 1);
  b.add(VtpBuilder::Points, "Points", flatten(centres(s)), 3);
  b.cells(VtpBuilder::Lines, lines);
  return b.str(static_cast<long>(s.spheres.size()));
}

std::string millVtp(const MillGeometry& m) {
  // Trough facets, the end walls (trough cross-section up to the mill top) and the side walls
  // up to the top of the chute.
  const double R = m.trough_radius, h = 0.5 * m.length;
  const int n = 180;
  std::vector<Eigen::Vector3d> p;
  std::vector<std::vector<std::int64_t>> polys;
  auto arc = [&](double x) {
    const auto k0 = static_cast<std::int64_t>(p.size());
    for (int k = 0; k <= n; ++k) {
      const double a = std::numbers::pi * (1.0 + static_cast<double>(k) / n);
      p.emplace_back(x, R * std::cos(a), R * std::sin(a));
    }
    return k0;
  };
  const std::int64_t a0 = arc(-h), a1 = arc(h);
  for (int k = 0; k < n; ++k) polys.push_back({a0 + k, a0 + k + 1, a1 + k + 1, a1 + k});
  for (double x : {-h, h}) {
    std::vector<std::int64_t> wall;
    const std::int64_t base = x < 0 ? a0 : a1;
    for (int k = 0; k <= n; ++k) wall.push_back(base + k);
    const auto t = static_cast<std::int64_t>(p.size());
    p.emplace_back(x, R, m.wall_top);
    p.emplace_back(x, -R, m.wall_top);
    wall.push_back(t);
    wall.push_back(t + 1);
    polys.push_back(wall);
  }
  for (double y : {-R, R}) {
    const auto t = static_cast<std::int64_t>(p.size());
    const double top = std::max(m.wall_top, m.chute_top);
    p.emplace_back(-h, y, 0);
    p.emplace_back(h, y, 0);
    p.emplace_back(h, y, top);
    p.emplace_back(-h, y, top);
    polys.push_back({t, t + 1, t + 2, t + 3});
  }
  VtpBuilder b;
  b.add(VtpBuilder::Points, "Points", flatten(p), 3);
  b.cells(VtpBuilder::Polys, polys);
  return b.str(static_cast<long>(p.size()));
}

std::string pvdCollection(const std::vector<std::pair<double, std::string>>& entries) {
  std::ostringstream x;
  x << "<?xml version=\"1.0\"?>\n"
       "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
       "  <Collection>\n";
  char t[32];
  for (const auto& [time, file] : entries) {
    std::snprintf(t, sizeof t, "%.17g", time);
    x << "    <DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\"" << file << "\"/>\n";
  }
  x << "  </Collection>\n</VTKFile>\n";
  return x.str();
}

VtkRecorder::VtkRecorder(const std::filesystem::path& outDir, const VtkSpec& spec)
    : dir_(outDir / "vtk"), schedule_(spec.interval) {
  prepareOutputDir(dir_);
}

void VtkRecorder::observe(double time, const SnapshotAt& snapshotAt) {
  double due = 0;
  bool wrote = false;
  while (schedule_.next(time, &due)) {
    const SceneSnapshot s = snapshotAt(due);
    if (s.has_mill && !millWritten_) {
      writeFileAtomic(dir_ / "mill.vtp", millVtp(s.mill));
      millWritten_ = true;
    }
    char name[32];
    const long k = schedule_.count() - 1;
    std::snprintf(name, sizeof name, "_%06ld.vtp", k);
    writeFileAtomic(dir_ / ("spheres" + std::string(name)), spheresVtp(s));
    spheres_.emplace_back(s.time, "spheres" + std::string(name));
    writeFileAtomic(dir_ / ("bars" + std::string(name)), barsVtp(s));
    bars_.emplace_back(s.time, "bars" + std::string(name));
    if (!s.bonds.empty()) {
      writeFileAtomic(dir_ / ("bonds" + std::string(name)), bondsVtp(s));
      bonds_.emplace_back(s.time, "bonds" + std::string(name));
    }
    wrote = true;
  }
  if (!wrote) return;
  writeFileAtomic(dir_ / "spheres.pvd", pvdCollection(spheres_));
  writeFileAtomic(dir_ / "bars.pvd", pvdCollection(bars_));
  if (!bonds_.empty()) writeFileAtomic(dir_ / "bonds.pvd", pvdCollection(bonds_));
}

}  // namespace rm
